// SPDX-License-Identifier: Apache-2.0
// What the report is built from: the per-strategy and baseline results files of one OUT
// directory, read back as JSON, with accessors for the counts at a lookahead. The report never
// needs the dataset or the models. A strategy is any OUT/<name>/results.json in the strategy
// results format; with several seeds, any OUT/seed_<s>/<name>/results.json, one entry per seed.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "streak/core/result.hpp"
#include "streak/eval/evaluation.hpp"
#include "streak/scene/time_grid.hpp"

namespace streak::experiment {

inline constexpr const char* kStrategyResultsFormat = "streak-experiment-strategy-results";
inline constexpr const char* kBaselineResultsFormat = "streak-experiment-baseline-results";

// Moved Correct, Moved Wrong, Moved Missed, Unmoved Correct, Unmoved Wrong (percent).
using Percentages = std::array<double, 5>;

// One strategy's results file from one seed.
struct SeedResults {
  std::string seed;    // "seed_3"; empty in the single-seed layout
  nlohmann::json doc;  // OUT[/seed_<s>]/<strategy>/results.json
};

struct ReportData {
  std::int32_t horizon_min = 10;
  std::size_t lookahead = 0;       // scene::Horizon::index()
  std::vector<std::string> seeds;  // "seed_1", ... in seed order; empty: the single-seed layout
  std::map<std::string, std::vector<SeedResults>> strategies;  // by directory name, each non-empty
  nlohmann::json baselines;                                    // null if none
  std::vector<std::string> households;                         // session order (the longest run's)
  std::vector<std::int64_t> session_sizes;                     // |D_k|, same order

  bool multi_seed() const { return !seeds.empty(); }
};

// Reads OUT. kIo if it holds neither strategy nor baseline results.
Result<ReportData> load_report_data(const std::filesystem::path& out_dir, scene::Horizon horizon);
// One seed of a multi-seed run as a single-seed run (its strategies, the shared baselines).
ReportData seed_view(const ReportData& data, const std::string& seed);

// The strategies found: those of `preferred` first in that order, then the others by name.
std::vector<std::string> ordered_strategies(const ReportData& data,
                                            const std::vector<std::string>& preferred);
// The strategy whose buffer Table V and Figure 4 show: streak, else streak-paper, else the first
// other one whose settings have a beta; nullopt if none.
std::optional<std::string> buffer_strategy(const ReportData& data);
// The furthest session any seed of the strategy completed (nullopt if none did).
std::optional<std::size_t> furthest_session(const std::vector<SeedResults>& runs);

// The raw counts of one evaluation result (eval::to_json layout) at lookahead l.
eval::OutcomeCounts counts_at(const nlohmann::json& result, std::size_t lookahead);
Percentages percentages(const eval::OutcomeCounts& counts);
// Mean of each of the five percentages over households (0 for none).
Percentages mean_percentages(const std::vector<Percentages>& per_household);

// Session record k of a strategy results document, or nullptr.
const nlohmann::json* session_record(const nlohmann::json& doc, std::size_t k);
// Evaluation of household j (session order) in a session record, or nullptr.
const nlohmann::json* session_evaluation(const nlohmann::json& record, std::size_t j);
// The counts after session k on household j at lookahead l, if present.
std::optional<eval::OutcomeCounts> matrix_counts(const nlohmann::json& doc, std::size_t k,
                                                 std::size_t j, std::size_t lookahead);
// Per-household percentages and summed counts of session record k at lookahead l.
struct SessionOutcome {
  std::vector<Percentages> per_household;
  eval::OutcomeCounts total;
};
std::optional<SessionOutcome> session_outcome(const nlohmann::json& doc, std::size_t k,
                                              std::size_t lookahead);
// A baseline's evaluation on a household, or nullptr.
const nlohmann::json* baseline_evaluation(const ReportData& data, const std::string& household,
                                          const std::string& baseline);

// f(doc) for each seed's results document of a strategy, the seeds without a value left out.
template <class F>
std::vector<double> over_seeds(const std::vector<SeedResults>& runs, F f) {
  std::vector<double> values;
  for (const SeedResults& run : runs) {
    if (const std::optional<double> v = f(run.doc)) values.push_back(*v);
  }
  return values;
}

// The five baselines in published order, with display names.
inline constexpr std::array<std::pair<const char*, const char*>, 5> kBaselineNames = {{
    {"LastSeen", "LastSeen"},
    {"StaticSemantic", "StaticSemantic"},
    {"LastSeenAndStaticSemantic", "LastSeen+StaticSemantic"},
    {"Fremen", "FreMEn"},
    {"FremenStateConditioned", "FreMEn state-conditioned"},
}};

// How a strategy is named in tables: the protocol's three by their role, any other by its name.
std::string display_name(const std::string& strategy);
// Markdown of every table (report.md without the header) and the gnuplot figures.
std::string render_report(const ReportData& data, bool with_figures);
// Writes OUT/plots/*.dat, plots.gp and runs gnuplot; false (with a warning) if gnuplot is missing.
bool write_plots(const std::filesystem::path& out_dir, const ReportData& data);

}  // namespace streak::experiment
