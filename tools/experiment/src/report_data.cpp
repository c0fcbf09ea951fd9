// SPDX-License-Identifier: Apache-2.0
// Reading an OUT directory's results back for the report (see report_data.hpp).
#include "report_data.hpp"

#include <algorithm>
#include <system_error>

#include <spdlog/spdlog.h>

#include "io.hpp"
#include "seeds.hpp"

namespace streak::experiment {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// Every DIR/<name>/results.json in the strategy results format, as seed's results of <name>.
Status load_strategies(const fs::path& dir, const std::string& seed, ReportData& data) {
  std::vector<fs::path> candidates;
  std::error_code ec;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir, ec)) {
    if (entry.is_directory() && fs::exists(entry.path() / "results.json")) {
      candidates.push_back(entry.path());
    }
  }
  std::sort(candidates.begin(), candidates.end());
  for (const fs::path& candidate : candidates) {
    auto doc = read_json(candidate / "results.json");
    if (!doc) return doc.error();
    if (!doc->is_object() || doc->value("format", std::string()) != kStrategyResultsFormat) {
      continue;  // the baselines, or a file of something else
    }
    const json households = doc->value("households", json::array());
    if (households.size() > data.households.size()) {
      data.households = households.get<std::vector<std::string>>();
      data.session_sizes =
          doc->value("session_sizes", json::array()).get<std::vector<std::int64_t>>();
    }
    data.strategies[candidate.filename().string()].push_back({seed, std::move(*doc)});
  }
  return ok_status();
}

}  // namespace

Result<ReportData> load_report_data(const fs::path& out_dir, scene::Horizon horizon) {
  ReportData data;
  data.horizon_min = horizon.minutes();
  data.lookahead = horizon.index();
  data.seeds = seed_dir_names(out_dir);
  if (data.seeds.empty()) {
    if (Status status = load_strategies(out_dir, "", data); !status) return status.error();
  } else {
    for (const std::string& seed : data.seeds) {
      if (Status status = load_strategies(out_dir / seed, seed, data); !status) {
        return status.error();
      }
    }
    ReportData outside;
    if (Status status = load_strategies(out_dir, "", outside); !status) return status.error();
    for (const auto& [name, runs] : outside.strategies) {
      spdlog::warn("{}: left out of the report over the seeds ({} holds seed_* directories)",
                   (out_dir / name).string(), out_dir.string());
    }
  }
  const fs::path baseline_path = out_dir / "baselines" / "results.json";
  if (fs::exists(baseline_path)) {
    auto doc = read_json(baseline_path);
    if (!doc) return doc.error();
    data.baselines = std::move(*doc);
    if (data.households.empty()) {
      for (const auto& [name, entry] : data.baselines.at("households").items()) {
        data.households.push_back(name);
      }
    }
  }
  if (data.strategies.empty() && data.baselines.is_null()) {
    return make_error(ErrorCode::kIo,
                      "{}: no results to report (no [seed_<s>/]<strategy>/results.json or "
                      "baselines/results.json)",
                      out_dir.string());
  }
  return data;
}

ReportData seed_view(const ReportData& data, const std::string& seed) {
  ReportData view = data;
  view.seeds.clear();
  view.strategies.clear();
  for (const auto& [name, runs] : data.strategies) {
    for (const SeedResults& run : runs) {
      if (run.seed == seed) view.strategies[name].push_back({"", run.doc});
    }
  }
  return view;
}

std::vector<std::string> ordered_strategies(const ReportData& data,
                                            const std::vector<std::string>& preferred) {
  std::vector<std::string> names;
  for (const std::string& name : preferred) {
    if (data.strategies.count(name)) names.push_back(name);
  }
  for (const auto& [name, runs] : data.strategies) {
    if (std::find(preferred.begin(), preferred.end(), name) == preferred.end()) {
      names.push_back(name);
    }
  }
  return names;
}

std::optional<std::string> buffer_strategy(const ReportData& data) {
  for (const std::string& name : ordered_strategies(data, {"streak", "streak-paper"})) {
    if (data.strategies.at(name).front().doc.at("settings").contains("beta")) return name;
  }
  return std::nullopt;
}

std::optional<std::size_t> furthest_session(const std::vector<SeedResults>& runs) {
  std::optional<std::size_t> furthest;
  for (const SeedResults& run : runs) {
    const std::size_t n = run.doc.at("sessions").size();
    if (n > 0 && (!furthest || n - 1 > *furthest)) furthest = n - 1;
  }
  return furthest;
}

eval::OutcomeCounts counts_at(const json& result, std::size_t lookahead) {
  const json& c = result.at("lookahead").at(lookahead);
  eval::OutcomeCounts counts;
  counts.n_moved_correct = c.at("correct").get<std::int64_t>();
  counts.n_moved_wrong = c.at("wrong").get<std::int64_t>();
  counts.n_moved_missed = c.at("missed").get<std::int64_t>();
  counts.n_unmoved_wrong = c.at("fp").get<std::int64_t>();
  counts.n_unmoved_correct = c.at("tn").get<std::int64_t>();
  return counts;
}

Percentages percentages(const eval::OutcomeCounts& c) {
  return {c.moved_correct_percent(), c.moved_wrong_percent(), c.moved_missed_percent(),
          c.unmoved_correct_percent(), c.unmoved_wrong_percent()};
}

Percentages mean_percentages(const std::vector<Percentages>& per_household) {
  Percentages mean{};
  if (per_household.empty()) return mean;
  for (const Percentages& p : per_household) {
    for (std::size_t i = 0; i < mean.size(); ++i) mean[i] += p[i];
  }
  for (double& v : mean) v /= static_cast<double>(per_household.size());
  return mean;
}

const json* session_record(const json& doc, std::size_t k) {
  const json& sessions = doc.at("sessions");
  if (k >= sessions.size() || sessions[k].value("skipped", false)) return nullptr;
  return &sessions[k];
}

const json* session_evaluation(const json& record, std::size_t j) {
  const json& evaluations = record.at("evaluations");
  for (const json& e : evaluations) {
    if (e.value("household", -1) == static_cast<std::int64_t>(j)) return &e;
  }
  return nullptr;
}

std::optional<eval::OutcomeCounts> matrix_counts(const json& doc, std::size_t k, std::size_t j,
                                                 std::size_t lookahead) {
  const json* record = session_record(doc, k);
  if (record == nullptr) return std::nullopt;
  const json* e = session_evaluation(*record, j);
  if (e == nullptr) return std::nullopt;
  return counts_at(*e, lookahead);
}

std::optional<SessionOutcome> session_outcome(const json& doc, std::size_t k,
                                              std::size_t lookahead) {
  const json* record = session_record(doc, k);
  if (record == nullptr) return std::nullopt;
  SessionOutcome outcome;
  for (const json& e : record->at("evaluations")) {
    const eval::OutcomeCounts counts = counts_at(e, lookahead);
    outcome.per_household.push_back(percentages(counts));
    outcome.total += counts;
  }
  return outcome;
}

const json* baseline_evaluation(const ReportData& data, const std::string& household,
                                const std::string& baseline) {
  if (data.baselines.is_null()) return nullptr;
  const json& households = data.baselines.at("households");
  if (!households.contains(household)) return nullptr;
  for (const json& e : households.at(household).at("evaluations")) {
    if (e.value("predictor", "") == baseline) return &e;
  }
  return nullptr;
}

std::string display_name(const std::string& strategy) {
  if (strategy == "finetuned") return "Finetuned (lower bound)";
  if (strategy == "joint") return "Complete / joint (upper bound)";
  if (strategy == "streak") return "**STREAK**";
  if (strategy == "streak-paper") return "**STREAK** (streak-paper)";
  return strategy;
}

}  // namespace streak::experiment
