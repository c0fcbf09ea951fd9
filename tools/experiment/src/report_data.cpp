// SPDX-License-Identifier: Apache-2.0
// Reading an OUT directory's results back for the report (see report_data.hpp).
#include "report_data.hpp"

#include "io.hpp"

namespace streak::experiment {

namespace fs = std::filesystem;
using nlohmann::json;

Result<ReportData> load_report_data(const fs::path& out_dir, std::int32_t horizon_min) {
  ReportData data;
  data.horizon_min = horizon_min;
  data.lookahead = static_cast<std::size_t>(horizon_min / 10 - 1);
  for (const char* name : {"finetuned", "joint", "streak"}) {
    const fs::path path = out_dir / name / "results.json";
    if (!fs::exists(path)) continue;
    auto doc = read_json(path);
    if (!doc) return doc.error();
    const json households = doc->value("households", json::array());
    if (households.size() > data.households.size()) {
      data.households = households.get<std::vector<std::string>>();
      data.session_sizes =
          doc->value("session_sizes", json::array()).get<std::vector<std::int64_t>>();
    }
    data.strategies[name] = std::move(*doc);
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
                      "{}: no results to report (no <strategy>/results.json or "
                      "baselines/results.json)",
                      out_dir.string());
  }
  return data;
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

const json* session_record(const ReportData& data, const std::string& strategy, std::size_t k) {
  const auto it = data.strategies.find(strategy);
  if (it == data.strategies.end()) return nullptr;
  const json& sessions = it->second.at("sessions");
  if (k >= sessions.size()) return nullptr;
  return &sessions[k];
}

const json* session_evaluation(const json& record, std::size_t j) {
  const json& evaluations = record.at("evaluations");
  for (const json& e : evaluations) {
    if (e.value("household", -1) == static_cast<std::int64_t>(j)) return &e;
  }
  return nullptr;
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

}  // namespace streak::experiment
