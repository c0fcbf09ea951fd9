// SPDX-License-Identifier: Apache-2.0
// report.md: the paper's Tables I-V laid out like the paper's, each cell "ours (paper)", plus the
// raw counts, every horizon, the buffer contents and the figures; and the merged results.json.
#include <cmath>
#include <optional>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "io.hpp"
#include "paper.hpp"
#include "report_data.hpp"
#include "streak/experiment/experiment.hpp"
#include "streak/learn/buffer_quota.hpp"

namespace streak::experiment {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const char* display_name(const std::string& strategy) {
  if (strategy == "finetuned") return "Finetuned (lower bound)";
  if (strategy == "joint") return "Complete / joint (upper bound)";
  return "**STREAK**";
}

std::string pct(double value) { return fmt::format("{:.2f}", value); }

std::string cell(std::optional<double> ours, std::optional<double> paper) {
  std::string text = ours ? pct(*ours) : "–";
  if (paper) text += fmt::format(" ({})", pct(*paper));
  return text;
}

// A table cell: a '|' inside it (|D_k|) is escaped so the table keeps its columns.
std::string escape_cell(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

std::string row(const std::vector<std::string>& cells) {
  std::string text = "|";
  for (const std::string& c : cells) {
    text += ' ';
    text += escape_cell(c);
    text += " |";
  }
  text += '\n';
  return text;
}

std::string header_row(const std::vector<std::string>& columns) {
  std::string rule = "|";
  for (std::size_t i = 0; i < columns.size(); ++i) rule += "---|";
  rule += '\n';
  return row(columns) + rule;
}

std::size_t n_sessions(const ReportData& data) { return data.households.size(); }

std::string session_label(std::size_t k) { return fmt::format("LS{}", k); }

std::string household_label(const ReportData& data, std::size_t j) {
  return fmt::format("D{} ({})", j, j < data.households.size() ? data.households[j] : "?");
}

// Settings line of each strategy that ran.
std::string settings_section(const ReportData& data) {
  std::string text = "## Settings\n\n";
  text += fmt::format(
      "Tables use horizon delta = {} min (lookahead index {}); every lookahead "
      "0-11 is in results.json. Sessions in order: ",
      data.horizon_min, data.lookahead);
  for (std::size_t k = 0; k < data.households.size(); ++k) {
    text +=
        fmt::format("{}{} = {} ({} samples)", k ? ", " : "", session_label(k), data.households[k],
                    k < data.session_sizes.size() ? data.session_sizes[k] : 0);
  }
  text += ".\n\n";
  for (const auto& [name, doc] : data.strategies) {
    const json& s = doc.at("settings");
    text += fmt::format("- {}: {} of {} sessions done, {} epochs, Adam lr {}, batch 1, seed {}",
                        name, doc.at("sessions").size(), n_sessions(data), s.value("n_epochs", 0),
                        s.value("learning_rate", 0.0), s.value("seed", 0));
    if (name == "streak") {
      text += fmt::format(", lambda {}, Fisher {}, beta {}, buffer rule {}", s.value("lambda", 0.0),
                          s.value("fisher_mode", std::string("?")), s.value("beta", 0.0),
                          s.value("buffer_rule", std::string("?")));
      if (s.contains("gamma")) text += fmt::format(", gamma {}", s.value("gamma", 0.0));
    }
    if (name == "joint") {
      text += fmt::format(
          ", shuffle every {}",
          s.value("joint_shuffle", std::string("epoch")) == "once" ? "session" : "epoch");
    }
    if (s.value("n_epochs", 0) != 50) text += " (**not the paper's 50 epochs**)";
    text += "\n";
  }
  return text + "\n";
}

// Last session's evaluations of a strategy: per-household percentages and summed counts.
struct LastSession {
  std::size_t session = 0;
  std::vector<Percentages> per_household;
  eval::OutcomeCounts total;
};

std::optional<LastSession> last_session(const ReportData& data, const std::string& strategy) {
  const auto it = data.strategies.find(strategy);
  if (it == data.strategies.end() || it->second.at("sessions").empty()) return std::nullopt;
  const json& record = it->second.at("sessions").back();
  LastSession last;
  last.session = record.at("session").get<std::size_t>();
  for (const json& e : record.at("evaluations")) {
    const eval::OutcomeCounts counts = counts_at(e, data.lookahead);
    last.per_household.push_back(percentages(counts));
    last.total += counts;
  }
  return last;
}

std::string table1(const ReportData& data) {
  std::string text = fmt::format(
      "## Table I: after the last session, mean over households (horizon {} min)\n\n"
      "Each cell: ours (paper); the paper's values are for HOMER (compare only a HOMER run). Mean "
      "of the per-household percentages over the households seen. "
      "Baselines are fitted on each household's own training days (no paper values: the STREAK "
      "paper does not report them).\n\n",
      data.horizon_min);
  text += header_row({"Method", "after", "Moved Correct", "Moved Wrong", "Moved Missed",
                      "Unmoved Correct", "Unmoved Wrong"});
  std::string raw = header_row({"Method", "correct", "wrong", "missed", "unmoved wrong (fp)",
                                "unmoved correct (tn)", "moved total", "unmoved total"});
  const std::array<std::pair<const char*, const std::array<double, 5>*>, 3> strategies = {{
      {"finetuned", &paper::kTable1Finetuned},
      {"joint", &paper::kTable1Complete},
      {"streak", &paper::kTable1Streak},
  }};
  for (const auto& [name, paper_row] : strategies) {
    const auto last = last_session(data, name);
    if (!last) continue;
    const Percentages mean = mean_percentages(last->per_household);
    const bool complete = last->session + 1 == n_sessions(data);
    std::vector<std::string> cells = {
        display_name(name),
        fmt::format("{}{}", session_label(last->session), complete ? "" : " (incomplete)")};
    for (std::size_t i = 0; i < 5; ++i) {
      cells.push_back(cell(mean[i], (complete && n_sessions(data) == 5)
                                        ? std::optional<double>((*paper_row)[i])
                                        : std::nullopt));
    }
    text += row(cells);
    const auto& t = last->total;
    raw += row({display_name(name), std::to_string(t.n_moved_correct),
                std::to_string(t.n_moved_wrong), std::to_string(t.n_moved_missed),
                std::to_string(t.n_unmoved_wrong), std::to_string(t.n_unmoved_correct),
                std::to_string(t.n_moved()), std::to_string(t.n_unmoved())});
  }
  for (const auto& [key, label] : kBaselineNames) {
    std::vector<Percentages> per_household;
    eval::OutcomeCounts total;
    for (const std::string& household : data.households) {
      if (const json* e = baseline_evaluation(data, household, key)) {
        const eval::OutcomeCounts counts = counts_at(*e, data.lookahead);
        per_household.push_back(percentages(counts));
        total += counts;
      }
    }
    if (per_household.empty()) continue;
    const Percentages mean = mean_percentages(per_household);
    std::vector<std::string> cells = {label, fmt::format("{} households", per_household.size())};
    for (double v : mean) cells.push_back(pct(v));
    text += row(cells);
    raw += row({label, std::to_string(total.n_moved_correct), std::to_string(total.n_moved_wrong),
                std::to_string(total.n_moved_missed), std::to_string(total.n_unmoved_wrong),
                std::to_string(total.n_unmoved_correct), std::to_string(total.n_moved()),
                std::to_string(total.n_unmoved())});
  }
  text += "\nRaw counts behind Table I (summed over the same households; nodes x test steps):\n\n";
  return text + raw + "\n";
}

// Moved Correct of a strategy after LS_k on household j, if present.
std::optional<eval::OutcomeCounts> matrix_counts(const ReportData& data,
                                                 const std::string& strategy, std::size_t k,
                                                 std::size_t j) {
  const json* record = session_record(data, strategy, k);
  if (record == nullptr) return std::nullopt;
  const json* e = session_evaluation(*record, j);
  if (e == nullptr) return std::nullopt;
  return counts_at(*e, data.lookahead);
}

std::string table2(const ReportData& data) {
  std::string text =
      "## Table II: finetuned after LS_k (rows) on the test days of household j <= k (columns), "
      "Moved Correct %\n\nEach cell: ours (paper); raw \"correct / moved\" below.\n\n";
  std::vector<std::string> columns = {"Train"};
  for (std::size_t j = 0; j < n_sessions(data); ++j) columns.push_back(household_label(data, j));
  text += header_row(columns);
  std::string raw = header_row(columns);
  for (std::size_t k = 0; k < n_sessions(data); ++k) {
    if (session_record(data, "finetuned", k) == nullptr) break;
    std::vector<std::string> cells = {fmt::format("Finetuned_{} on D{}", k, k)};
    std::vector<std::string> raw_cells = cells;
    for (std::size_t j = 0; j < n_sessions(data); ++j) {
      const auto counts = j <= k ? matrix_counts(data, "finetuned", k, j) : std::nullopt;
      if (!counts) {
        cells.push_back("-");
        raw_cells.push_back("-");
        continue;
      }
      const std::optional<double> paper_value =
          (k < 5 && j < 5) ? std::optional<double>(paper::kTable2Finetuned[k][j]) : std::nullopt;
      cells.push_back(cell(counts->moved_correct_percent(), paper_value));
      raw_cells.push_back(fmt::format("{} / {}", counts->n_moved_correct, counts->n_moved()));
    }
    text += row(cells);
    raw += row(raw_cells);
  }
  return text + "\n" + raw + "\n";
}

std::string table3(const ReportData& data) {
  std::string text =
      "## Table III: Moved Correct % on the newest household D_k right after LS_k\n\n"
      "Each cell: ours (paper). Finetuned added for reference (paper: Table II's diagonal).\n\n";
  std::vector<std::string> columns = {"Method"};
  for (std::size_t j = 0; j < n_sessions(data); ++j) columns.push_back(household_label(data, j));
  text += header_row(columns);
  const std::array<std::pair<const char*, std::optional<std::array<double, 5>>>, 3> rows = {{
      {"joint", paper::kTable3Complete},
      {"streak", paper::kTable3Streak},
      {"finetuned", std::array<double, 5>{44.35, 36.98, 44.33, 34.11, 35.88}},
  }};
  for (const auto& [name, paper_row] : rows) {
    if (data.strategies.count(name) == 0) continue;
    std::vector<std::string> cells = {display_name(name)};
    for (std::size_t k = 0; k < n_sessions(data); ++k) {
      const auto counts = matrix_counts(data, name, k, k);
      const std::optional<double> paper_value =
          (paper_row && k < 5) ? std::optional<double>((*paper_row)[k]) : std::nullopt;
      cells.push_back(counts ? fmt::format("{} [{}/{}]",
                                           cell(counts->moved_correct_percent(), paper_value),
                                           counts->n_moved_correct, counts->n_moved())
                             : cell(std::nullopt, paper_value));
    }
    text += row(cells);
  }
  return text + "\nBrackets: raw correct / moved.\n\n";
}

std::string table4(const ReportData& data) {
  std::string text =
      "## Table IV: training time per session (minutes)\n\n"
      "Ours: wall time of the epoch loop (train_session) on this machine's CPU, one process per "
      "strategy; STREAK's Fisher and buffer rebuild listed separately. Paper: RTX 3080 GPU.\n\n";
  std::vector<std::string> columns = {"Method"};
  for (std::size_t k = 0; k < n_sessions(data); ++k) columns.push_back(session_label(k));
  columns.push_back("Total");
  columns.push_back("ms / step");
  text += header_row(columns);
  for (const char* name : {"joint", "streak", "finetuned"}) {
    if (data.strategies.count(name) == 0) continue;
    std::vector<std::string> cells = {fmt::format("{} (ours, CPU)", display_name(name))};
    std::vector<std::string> extra = {
        fmt::format("{} Fisher + curation (ours)", display_name(name))};
    double total = 0.0;
    double total_extra = 0.0;
    double steps = 0.0;
    for (std::size_t k = 0; k < n_sessions(data); ++k) {
      const json* record = session_record(data, name, k);
      if (record == nullptr) {
        cells.push_back("–");
        extra.push_back("–");
        continue;
      }
      const double minutes = record->value("train_seconds", 0.0) / 60.0;
      const double other =
          (record->value("fisher_seconds", 0.0) + record->value("curation_seconds", 0.0)) / 60.0;
      total += minutes;
      total_extra += other;
      steps += record->value("n_steps", 0.0);
      cells.push_back(fmt::format("{:.1f}", minutes));
      extra.push_back(fmt::format("{:.2f}", other));
    }
    cells.push_back(fmt::format("{:.1f}", total));
    cells.push_back(steps > 0 ? fmt::format("{:.3f}", total * 60000.0 / steps) : "–");
    text += row(cells);
    if (std::string(name) == "streak") {
      extra.push_back(fmt::format("{:.2f}", total_extra));
      extra.push_back("");
      text += row(extra);
    }
  }
  auto paper_row = [&](const char* label, const std::array<double, 5>& values, double total) {
    std::vector<std::string> cells = {label};
    for (std::size_t k = 0; k < n_sessions(data); ++k) {
      cells.push_back(k < 5 ? fmt::format("{:.1f}", values[k]) : "–");
    }
    cells.push_back(fmt::format("{:.1f}", total));
    cells.push_back("");
    return row(cells);
  };
  text += paper_row("Complete (paper, GPU)", paper::kTable4Complete, paper::kTable4CompleteTotal);
  text += paper_row("STREAK (paper, GPU)", paper::kTable4Streak, paper::kTable4StreakTotal);
  return text + "\n";
}

std::string sizes_row(const std::string& label, const std::vector<std::int64_t>& sizes,
                      std::size_t n) {
  std::vector<std::string> cells = {label};
  std::int64_t total = 0;
  for (std::size_t k = 0; k < n; ++k) {
    if (k < sizes.size()) {
      cells.push_back(std::to_string(sizes[k]));
      total += sizes[k];
    } else {
      cells.push_back("–");
    }
  }
  cells.push_back(std::to_string(total));
  return row(cells);
}

std::string table5(const ReportData& data) {
  const std::size_t n = std::max<std::size_t>(n_sessions(data), 5);
  std::string text =
      "## Table V: training samples per session\n\n"
      "STREAK trains LS_k on |D_k| + |M_{k-1}|. The paper's formula (eq. 7, our default) keeps "
      "floor(|D_j| / (beta (k - j + 1))) of every session j <= k; the geometric rule keeps "
      "ceil(|D| / beta) of the newest and floor(2/3) of each older session's previous quota, "
      "which reproduces the paper's Table V exactly at |D| = 5175.\n\n";
  std::vector<std::string> columns = {"Method"};
  for (std::size_t k = 0; k < n; ++k) columns.push_back(session_label(k));
  columns.push_back("Total");
  text += header_row(columns);
  for (const char* name : {"joint", "streak", "finetuned"}) {
    const auto it = data.strategies.find(name);
    if (it == data.strategies.end()) continue;
    std::vector<std::int64_t> sizes;
    for (const json& record : it->second.at("sessions")) {
      sizes.push_back(record.value("n_train_samples", std::int64_t{0}));
    }
    text += sizes_row(fmt::format("{} (ours, actual)", display_name(name)), sizes, n);
  }
  learn::BufferConfig paper_rule;
  learn::BufferConfig geometric;
  geometric.rule = learn::BufferRule::kGeometric;
  if (const auto it = data.strategies.find("streak"); it != data.strategies.end()) {
    paper_rule.beta = geometric.beta = it->second.at("settings").value("beta", 10.0);
  }
  const std::vector<std::int64_t>& ours = data.session_sizes;
  text += sizes_row("Complete, our |D_k|", learn::joint_training_sizes(ours), n);
  text += sizes_row("STREAK paper formula, our |D_k|",
                    learn::streak_training_sizes(paper_rule, ours), n);
  text += sizes_row("STREAK geometric rule, our |D_k|",
                    learn::streak_training_sizes(geometric, ours), n);
  const std::vector<std::int64_t> constant(5, paper::kMeanSessionSize);
  learn::BufferConfig paper10;
  learn::BufferConfig geometric10;
  geometric10.rule = learn::BufferRule::kGeometric;
  text += sizes_row("STREAK paper formula, |D| = 5175, beta 10",
                    learn::streak_training_sizes(paper10, constant), n);
  text += sizes_row("STREAK geometric rule, |D| = 5175, beta 10",
                    learn::streak_training_sizes(geometric10, constant), n);
  text += sizes_row("Complete (paper)",
                    {paper::kTable5Complete.begin(), paper::kTable5Complete.end()}, n);
  text +=
      sizes_row("STREAK (paper)", {paper::kTable5Streak.begin(), paper::kTable5Streak.end()}, n);

  // The buffer contents STREAK actually kept.
  if (const auto it = data.strategies.find("streak"); it != data.strategies.end()) {
    text += "\nSTREAK memory M_k after each session (kept / candidates per source session):\n\n";
    text += header_row({"after", "|M_k|", "per session j: kept / candidates (of |D_j|)"});
    for (const json& record : it->second.at("sessions")) {
      if (!record.contains("memory")) continue;
      std::string parts;
      for (const json& s : record.at("memory").at("sessions")) {
        parts +=
            fmt::format("{}j={}: {} / {} ({})", parts.empty() ? "" : ", ", s.value("session", 0),
                        s.value("n_kept", 0), s.value("n_candidates", 0), s.value("n_source", 0));
      }
      text += row({session_label(record.value("session", std::size_t{0})),
                   std::to_string(record.at("memory").value("n_kept", 0)), parts});
    }
  }
  return text + "\n";
}

std::string horizon_table(const ReportData& data) {
  std::string text =
      "## Moved Correct % by horizon after the last session (ours, mean over households)\n\n";
  std::vector<std::string> columns = {"Method"};
  for (int l = 0; l < 12; ++l) columns.push_back(fmt::format("{} min", 10 * (l + 1)));
  text += header_row(columns);
  ReportData at = data;
  for (const char* name : {"finetuned", "joint", "streak"}) {
    if (!last_session(data, name)) continue;
    std::vector<std::string> cells = {display_name(name)};
    for (std::size_t l = 0; l < 12; ++l) {
      at.lookahead = l;
      cells.push_back(pct(mean_percentages(last_session(at, name)->per_household)[0]));
    }
    text += row(cells);
  }
  for (const auto& [key, label] : kBaselineNames) {
    std::vector<std::string> cells = {label};
    bool any = false;
    for (std::size_t l = 0; l < 12; ++l) {
      std::vector<Percentages> per_household;
      for (const std::string& household : data.households) {
        if (const json* e = baseline_evaluation(data, household, key)) {
          per_household.push_back(percentages(counts_at(*e, l)));
        }
      }
      any = any || !per_household.empty();
      cells.push_back(pct(mean_percentages(per_household)[0]));
    }
    if (any) text += row(cells);
  }
  return text + "\n";
}

}  // namespace

std::string render_report(const ReportData& data, bool with_figures) {
  std::string text = settings_section(data);
  text += table1(data);
  if (data.strategies.count("finetuned")) text += table2(data);
  text += table3(data);
  text += table4(data);
  text += table5(data);
  text += horizon_table(data);
  if (with_figures) {
    text +=
        "## Figures\n\n"
        "Figure 3 (like the paper's): Moved Correct per household after the last session.\n\n"
        "![Figure 3](plots/fig3_moved_correct.png)\n\n"
        "Moved Correct on each household after every session (finetuned solid, STREAK "
        "dashed).\n\n![Figure 3, per session](plots/fig3_per_session.png)\n\n"
        "Figure 4 (like the paper's): STREAK training samples per session, |D| + |M_{k-1}|, "
        "both rules forecast to 20 sessions at a constant mean |D|, with the paper's values.\n\n"
        "![Figure 4](plots/fig4_buffer.png)\n\n";
  }
  return text;
}

Status write_report(const ReportOptions& options) {
  std::int32_t horizon = options.horizon_min;
  if (horizon == 0) {
    horizon = 10;
    if (auto experiment = read_json(options.out_dir / "experiment.json")) {
      horizon = experiment->value("horizon_min", 10);
    }
  }
  if (horizon < 10 || horizon > 120 || horizon % 10 != 0) {
    return make_error(ErrorCode::kConfig, "--horizon-min must be 10, 20, ..., 120, got {}",
                      horizon);
  }
  auto data = load_report_data(options.out_dir, horizon);
  if (!data) return data.error();

  json merged{{"format", "streak-experiment-results"},
              {"version", 1},
              {"horizon_min", horizon},
              {"households", data->households},
              {"session_sizes", data->session_sizes},
              {"strategies", json::object()},
              {"baselines", data->baselines}};
  for (const auto& [name, doc] : data->strategies) merged["strategies"][name] = doc;
  if (Status status = write_json(options.out_dir / "results.json", merged); !status) return status;

  const bool figures = options.plots && write_plots(options.out_dir, *data);
  const std::string text =
      "# STREAK experiment report\n\nGenerated by `streak-experiment` from the results files in "
      "this directory (`results.json` holds every raw count, all 12 lookaheads and the change-type "
      "breakdown). Cells read \"ours (paper)\"; the paper's numbers come from the STREAK "
      "paper.\n\n" +
      render_report(*data, figures);
  return write_file_atomically(options.out_dir / "report.md", text);
}

}  // namespace streak::experiment
