// SPDX-License-Identifier: Apache-2.0
// JSON output of the evaluation results (see json.hpp).
#include "streak/eval/json.hpp"

namespace streak::eval {

void to_json(nlohmann::json& j, const EvaluationOptions& options) {
  j = nlohmann::json{{"n_lookahead", options.n_lookahead},
                     {"confidence_threshold", options.rule.threshold},
                     {"move_ratio", options.rule.move_ratio}};
}

void to_json(nlohmann::json& j, const OutcomeCounts& counts) {
  j = nlohmann::json{{"correct", counts.n_moved_correct},
                     {"wrong", counts.n_moved_wrong},
                     {"missed", counts.n_moved_missed},
                     {"fp", counts.n_unmoved_wrong},
                     {"tn", counts.n_unmoved_correct},
                     {"moved_correct_percent", counts.moved_correct_percent()},
                     {"moved_wrong_percent", counts.moved_wrong_percent()},
                     {"moved_missed_percent", counts.moved_missed_percent()},
                     {"unmoved_correct_percent", counts.unmoved_correct_percent()},
                     {"unmoved_wrong_percent", counts.unmoved_wrong_percent()}};
}

void to_json(nlohmann::json& j, const EvaluationResult& result) {
  nlohmann::json by_change_type = nlohmann::json::array();
  for (const ChangeTypeCounts& cell : result.by_change_type) {
    nlohmann::json per_type;
    per_type["none"] = cell[static_cast<std::size_t>(scene::ChangeType::kNone)];
    per_type["leaves_home"] = cell[static_cast<std::size_t>(scene::ChangeType::kLeavesHome)];
    per_type["other"] = cell[static_cast<std::size_t>(scene::ChangeType::kOther)];
    per_type["returns_home"] = cell[static_cast<std::size_t>(scene::ChangeType::kReturnsHome)];
    by_change_type.push_back(std::move(per_type));
  }
  j = nlohmann::json{
      {"predictor", result.predictor},    {"household", result.household},
      {"options", result.options},        {"n_days", result.n_days},
      {"n_samples", result.n_samples},    {"n_evaluated_nodes", result.n_evaluated_nodes},
      {"lookahead", result.by_lookahead}, {"by_change_type", std::move(by_change_type)}};
  if (!result.by_ratio.empty()) {
    nlohmann::json by_ratio = nlohmann::json::array();
    for (const auto& swept : result.by_ratio) {
      by_ratio.push_back({{"move_ratio", swept.move_ratio}, {"lookahead", swept.by_lookahead}});
    }
    j["by_move_ratio"] = std::move(by_ratio);
  }
}

}  // namespace streak::eval
