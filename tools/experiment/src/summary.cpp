// SPDX-License-Identifier: Apache-2.0
// The validation summary over run directories (see summary.hpp).
#include "streak/experiment/summary.hpp"

#include <algorithm>
#include <map>
#include <optional>
#include <set>
#include <string>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include "report_data.hpp"
#include "streak/experiment/stats.hpp"
#include "streak/experiment/validation_split.hpp"

namespace streak::experiment {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using Values = std::vector<double>;  // one per seed that has the value

struct SessionSummary {
  Values mean_moved_correct;    // over households 0..k
  Values newest_moved_correct;  // household k
  Values backward_transfer;     // BWT_k; empty for k = 0
};

struct Row {
  std::string run;
  std::string strategy;
  std::size_t n_seeds = 1;
  json settings;  // the first seed's
  // The settings that differ between rows; nullopt where this row does not have the key.
  std::map<std::string, std::optional<std::string>> differing;
  std::vector<SessionSummary> sessions;  // every session of the run
  Values unmoved_correct;                // after the last session
  Values moved_missed;
};

std::optional<double> moved_correct(const json& doc, std::size_t k, std::size_t j,
                                    std::size_t lookahead) {
  const auto counts = matrix_counts(doc, k, j, lookahead);
  if (!counts) return std::nullopt;
  return counts->moved_correct_percent();
}

// BWT_k = mean over j < k of (MC_{k,j} - MC_{j,j}); nullopt for k = 0 or a missing cell.
std::optional<double> backward_transfer(const json& doc, std::size_t k, std::size_t lookahead) {
  if (k == 0) return std::nullopt;
  double sum = 0.0;
  for (std::size_t j = 0; j < k; ++j) {
    const auto now = moved_correct(doc, k, j, lookahead);
    const auto then = moved_correct(doc, j, j, lookahead);
    if (!now || !then) return std::nullopt;
    sum += *now - *then;
  }
  return sum / static_cast<double>(k);
}

Row summarize_strategy(const std::string& run, const std::string& strategy,
                       const std::vector<SeedResults>& runs, std::size_t n_seeds,
                       std::size_t lookahead) {
  Row row{run, strategy, n_seeds, runs.front().doc.at("settings"), {}, {}, {}, {}};
  const std::size_t n_sessions = runs.front().doc.value("households", json::array()).size();
  for (std::size_t k = 0; k < n_sessions; ++k) {
    SessionSummary s;
    s.mean_moved_correct = over_seeds(runs, [&](const json& doc) -> std::optional<double> {
      const auto outcome = session_outcome(doc, k, lookahead);
      if (!outcome) return std::nullopt;
      return mean_percentages(outcome->per_household)[0];
    });
    s.newest_moved_correct =
        over_seeds(runs, [&](const json& doc) { return moved_correct(doc, k, k, lookahead); });
    s.backward_transfer =
        over_seeds(runs, [&](const json& doc) { return backward_transfer(doc, k, lookahead); });
    row.sessions.push_back(std::move(s));
  }
  const auto after_last = [&](std::size_t i) {
    return over_seeds(runs, [&](const json& doc) -> std::optional<double> {
      if (n_sessions == 0) return std::nullopt;
      const auto outcome = session_outcome(doc, n_sessions - 1, lookahead);
      if (!outcome) return std::nullopt;
      return mean_percentages(outcome->per_household)[i];
    });
  };
  row.moved_missed = after_last(2);
  row.unmoved_correct = after_last(3);
  return row;
}

// The settings a reader compares variants by: everything but the seed, the strategy (a column of
// its own) and the per-session fingerprints (the households' names stand for them).
std::map<std::string, std::string> comparable_settings(const json& settings) {
  std::map<std::string, std::string> flat;
  for (const auto& [key, value] : settings.items()) {
    if (key == "seed" || key == "strategy" || key == "sessions") continue;
    flat[key] = value.is_string() ? value.get<std::string>() : value.dump();
  }
  std::vector<std::string> households;
  for (const json& session : settings.value("sessions", json::array())) {
    households.push_back(session.value("household", std::string("?")));
  }
  flat["households"] = fmt::format("{}", fmt::join(households, " "));
  return flat;
}

void mark_differing_settings(std::vector<Row>& rows) {
  std::vector<std::map<std::string, std::string>> flat;
  std::set<std::string> keys;
  for (const Row& row : rows) {
    flat.push_back(comparable_settings(row.settings));
    for (const auto& [key, value] : flat.back()) keys.insert(key);
  }
  for (const std::string& key : keys) {
    const auto value_of = [&](std::size_t i) -> std::optional<std::string> {
      const auto it = flat[i].find(key);
      if (it == flat[i].end()) return std::nullopt;
      return it->second;
    };
    bool differs = false;
    for (std::size_t i = 1; i < rows.size(); ++i) differs = differs || value_of(i) != value_of(0);
    if (!differs) continue;
    for (std::size_t i = 0; i < rows.size(); ++i) rows[i].differing[key] = value_of(i);
  }
}

// The sort key: the last session's mean Moved Correct (nullopt: no seed got there).
std::optional<double> last_mean_moved_correct(const Row& row) {
  if (row.sessions.empty() || row.sessions.back().mean_moved_correct.empty()) return std::nullopt;
  return mean_sd(row.sessions.back().mean_moved_correct).mean;
}

json stat_json(const Values& values) {
  if (values.empty()) return nullptr;
  const MeanSd s = mean_sd(values);
  return json{{"mean", s.mean}, {"sd", s.n < 2 ? json(nullptr) : json(s.sd)}, {"n", s.n}};
}

json differing_json(const Row& row) {
  json differing = json::object();
  for (const auto& [key, value] : row.differing) {
    differing[key] = value ? json(*value) : json(nullptr);
  }
  return differing;
}

json rows_json(const std::vector<Row>& rows, std::int32_t horizon_min) {
  json out_rows = json::array();
  for (const Row& row : rows) {
    json sessions = json::array();
    for (std::size_t k = 0; k < row.sessions.size(); ++k) {
      const SessionSummary& s = row.sessions[k];
      sessions.push_back({{"session", k},
                          {"mean_moved_correct", stat_json(s.mean_moved_correct)},
                          {"newest_moved_correct", stat_json(s.newest_moved_correct)},
                          {"backward_transfer", stat_json(s.backward_transfer)}});
    }
    out_rows.push_back(
        {{"run", row.run},
         {"strategy", row.strategy},
         {"n_seeds", row.n_seeds},
         {"settings", row.settings},
         {"differing_settings", differing_json(row)},
         {"sessions", sessions},
         {"last_session",
          {{"session", row.sessions.empty() ? json(nullptr) : json(row.sessions.size() - 1)},
           {"unmoved_correct", stat_json(row.unmoved_correct)},
           {"moved_missed", stat_json(row.moved_missed)}}}});
  }
  return json{{"format", "streak-experiment-summary"},
              {"version", 1},
              {"horizon_min", horizon_min},
              {"rows", out_rows}};
}

// Which days every row was scored on, or that they differ (then validation_days is a column).
std::string days_line(const std::vector<Row>& rows) {
  std::set<std::int32_t> splits;
  for (const Row& row : rows) splits.insert(recorded_validation_days(row.settings));
  if (splits.size() > 1) return "Evaluation days differ between rows: see validation_days.";
  const std::int32_t n = *splits.begin();
  return n == 0 ? "Evaluation days: TEST."
                : fmt::format("Evaluation days: VALIDATION (each household's {}).",
                              evaluation_days_name(n));
}

std::string rows_markdown(const std::vector<Row>& rows, std::int32_t horizon_min) {
  std::size_t n_sessions = 0;
  for (const Row& row : rows) n_sessions = std::max(n_sessions, row.sessions.size());
  std::string text = fmt::format(
      "# Validation summary: Moved Correct % at horizon {} min\n\n{} Each cell: mean ± sd over "
      "the seeds (sample sd), [n=k] when fewer seeds than the row's got there. \"mean\" is over "
      "the households seen so far, \"newest\" the household just trained on, BWT_k the mean over "
      "j < k of MC_{{k,j}} - MC_{{j,j}}. Sorted by the last session's mean, best first.\n\n",
      horizon_min, days_line(rows));
  std::vector<std::string> columns = {"run", "strategy", "seeds", "settings that differ"};
  for (std::size_t k = 0; k < n_sessions; ++k) {
    columns.push_back(fmt::format("LS{} mean", k));
    columns.push_back(fmt::format("LS{} newest", k));
    if (k > 0) columns.push_back(fmt::format("LS{} BWT", k));
  }
  columns.push_back("Unmoved Correct (last)");
  columns.push_back("Moved Missed (last)");
  text += fmt::format("| {} |\n|", fmt::join(columns, " | "));
  for (std::size_t i = 0; i < columns.size(); ++i) text += "---|";
  text += "\n";
  for (const Row& row : rows) {
    std::vector<std::string> differing;
    for (const auto& [key, value] : row.differing) {
      if (value) differing.push_back(key + "=" + *value);
    }
    std::vector<std::string> cells = {row.run, row.strategy, std::to_string(row.n_seeds),
                                      fmt::format("{}", fmt::join(differing, ", "))};
    for (std::size_t k = 0; k < n_sessions; ++k) {
      const SessionSummary* s = k < row.sessions.size() ? &row.sessions[k] : nullptr;
      cells.push_back(s ? format_mean_sd(s->mean_moved_correct, row.n_seeds) : "–");
      cells.push_back(s ? format_mean_sd(s->newest_moved_correct, row.n_seeds) : "–");
      if (k > 0) cells.push_back(s ? format_mean_sd(s->backward_transfer, row.n_seeds) : "–");
    }
    cells.push_back(format_mean_sd(row.unmoved_correct, row.n_seeds));
    cells.push_back(format_mean_sd(row.moved_missed, row.n_seeds));
    text += fmt::format("| {} |\n", fmt::join(cells, " | "));
  }
  return text;
}

}  // namespace

Status summarize_runs(const SummarizeOptions& options, std::ostream& out) {
  const auto horizon = scene::Horizon::from_minutes(options.horizon_min);
  if (!horizon) return horizon.error();
  if (options.out_dirs.empty()) {
    return make_error(ErrorCode::kConfig, "summarize: name at least one run directory");
  }
  std::vector<Row> rows;
  for (const fs::path& dir : options.out_dirs) {
    auto data = load_report_data(dir, *horizon);
    if (!data) return data.error();
    const std::size_t n_seeds = data->multi_seed() ? data->seeds.size() : 1;
    for (const auto& [strategy, runs] : data->strategies) {
      rows.push_back(summarize_strategy(dir.string(), strategy, runs, n_seeds, data->lookahead));
    }
  }
  if (rows.empty()) {
    std::vector<std::string> dirs;
    for (const fs::path& dir : options.out_dirs) dirs.push_back(dir.string());
    return make_error(ErrorCode::kIo, "summarize: no strategy results in {}",
                      fmt::join(dirs, ", "));
  }
  mark_differing_settings(rows);
  std::stable_sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) {
    const auto x = last_mean_moved_correct(a);
    const auto y = last_mean_moved_correct(b);
    return x && (!y || *x > *y);
  });
  if (options.json) {
    out << rows_json(rows, options.horizon_min).dump(1) << "\n";
  } else {
    out << rows_markdown(rows, options.horizon_min);
  }
  return ok_status();
}

}  // namespace streak::experiment
