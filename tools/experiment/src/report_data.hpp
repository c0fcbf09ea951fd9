// SPDX-License-Identifier: Apache-2.0
// What the report is built from: the per-strategy and baseline results files of one OUT
// directory, read back as JSON, with accessors for the counts at a lookahead. The report never
// needs the dataset or the models.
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

namespace streak::experiment {

// Moved Correct, Moved Wrong, Moved Missed, Unmoved Correct, Unmoved Wrong (percent).
using Percentages = std::array<double, 5>;

struct ReportData {
  std::int32_t horizon_min = 10;
  std::size_t lookahead = 0;                         // horizon_min / 10 - 1
  std::map<std::string, nlohmann::json> strategies;  // "finetuned", "joint", "streak"
  nlohmann::json baselines;                          // null if none
  std::vector<std::string> households;               // session order (the longest run's)
  std::vector<std::int64_t> session_sizes;           // |D_k|, same order
};

// Reads OUT. kIo if it holds neither strategy nor baseline results.
Result<ReportData> load_report_data(const std::filesystem::path& out_dir, std::int32_t horizon_min);

// The raw counts of one evaluation result (eval::to_json layout) at lookahead l.
eval::OutcomeCounts counts_at(const nlohmann::json& result, std::size_t lookahead);
Percentages percentages(const eval::OutcomeCounts& counts);
// Mean of each of the five percentages over households (0 for none).
Percentages mean_percentages(const std::vector<Percentages>& per_household);

// Session record k of a strategy, or nullptr.
const nlohmann::json* session_record(const ReportData& data, const std::string& strategy,
                                     std::size_t k);
// Evaluation of household j (session order) in a session record, or nullptr.
const nlohmann::json* session_evaluation(const nlohmann::json& record, std::size_t j);
// A baseline's evaluation on a household, or nullptr.
const nlohmann::json* baseline_evaluation(const ReportData& data, const std::string& household,
                                          const std::string& baseline);

// The five baselines in published order, with display names.
inline constexpr std::array<std::pair<const char*, const char*>, 5> kBaselineNames = {{
    {"LastSeen", "LastSeen"},
    {"StaticSemantic", "StaticSemantic"},
    {"LastSeenAndStaticSemantic", "LastSeen+StaticSemantic"},
    {"Fremen", "FreMEn"},
    {"FremenStateConditioned", "FreMEn state-conditioned"},
}};

// Markdown of every table (report.md without the header) and the gnuplot figures.
std::string render_report(const ReportData& data, bool with_figures);
// Writes OUT/plots/*.dat, plots.gp and runs gnuplot; false (with a warning) if gnuplot is missing.
bool write_plots(const std::filesystem::path& out_dir, const ReportData& data);

}  // namespace streak::experiment
