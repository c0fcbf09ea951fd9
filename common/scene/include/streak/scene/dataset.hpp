// SPDX-License-Identifier: Apache-2.0
// Loading a dataset directory in either form of the README: the compact event logs
// (DIR/union_nodes.csv, DIR/householdN/{nodes.csv,days.csv,train/,test/}) or the raw generator
// output (DIR/raw/householdN/ or DIR/householdN/ with classes.json and routines_*/NNN.json.gz).
// DatasetSource lists and reads the pieces one at a time (the ingest service streams day logs
// from it); load_dataset() builds every household's samples at once.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "streak/core/result.hpp"
#include "streak/scene/day_log.hpp"
#include "streak/scene/event_log.hpp"
#include "streak/scene/types.hpp"
#include "streak/scene/vocabulary.hpp"

namespace streak::scene {

enum class DatasetForm : std::uint8_t {
  kAuto = 0,     // compact if present, else raw
  kCompact = 1,  // README form (b)
  kRaw = 2,      // README form (a)
};

const char* form_name(DatasetForm form);

// Inverse of form_name ("auto", "compact", "raw"), for command-line flags.
inline Result<DatasetForm> parse_form(std::string_view text) {
  for (DatasetForm form : {DatasetForm::kAuto, DatasetForm::kCompact, DatasetForm::kRaw}) {
    if (text == form_name(form)) return form;
  }
  return make_error(ErrorCode::kConfig, "unknown dataset form '{}' (auto, compact or raw)", text);
}

struct LoadOptions {
  DatasetForm form = DatasetForm::kAuto;
  double dt_min = kDefaultDtMin;  // grid step of the samples
};

struct Household {
  std::string name;        // "household0"
  HouseholdNodes nodes;    // the household's own nodes
  std::vector<Day> train;  // in day order
  std::vector<Day> test;
  ParentVector home;  // size N: home_locations(train.front())
};

struct Dataset {
  DatasetForm form = DatasetForm::kCompact;  // the form actually read
  Vocabulary vocabulary;
  std::vector<Household> households;  // in household number order
};

class DatasetSource {
 public:
  // Detects the form (an explicit form must be present) and reads the vocabulary: union_nodes.csv
  // in DIR (or in the raw root), else for a raw dataset the union of the households' classes.json
  // nodes in household order with initial parents from each one's first training graph.
  static Result<DatasetSource> open(const std::filesystem::path& dir,
                                    DatasetForm form = DatasetForm::kAuto);

  DatasetForm form() const { return form_; }
  const Vocabulary& vocabulary() const { return vocabulary_; }
  // "householdN" folder names, ordered by N.
  const std::vector<std::string>& household_names() const { return household_names_; }
  // The folder holding the householdN folders (DIR, or DIR/raw for a raw dataset).
  const std::filesystem::path& root() const { return root_; }
  // The household's nodes (nodes.csv, or classes.json without clothes_* nodes).
  Result<HouseholdNodes> household_nodes(const std::string& name) const;
  // Every day of the household as rows, train days then test days, each in day order.
  // bad_rows: what a malformed row of a compact event log does (DayLog::skipped_rows).
  Result<std::vector<DayLog>> day_logs(const std::string& name, const HouseholdNodes& nodes,
                                       BadRows bad_rows = BadRows::kFail) const;

 private:
  DatasetForm form_ = DatasetForm::kCompact;
  std::filesystem::path root_;  // folder holding the householdN folders
  Vocabulary vocabulary_;
  std::vector<std::string> household_names_;
};

// Every household with its samples. Compact days are also checked against days.csv
// (num_samples, num_moves). Errors name the file and line (or graph) that broke a rule.
Result<Dataset> load_dataset(const std::filesystem::path& dir, const LoadOptions& options = {});

// Convenience for streaming one household: open + household_nodes + day_logs.
Result<std::vector<DayLog>> list_day_logs(const std::filesystem::path& dir,
                                          const std::string& household,
                                          DatasetForm form = DatasetForm::kAuto);

}  // namespace streak::scene
