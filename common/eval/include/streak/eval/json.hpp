// SPDX-License-Identifier: Apache-2.0
// nlohmann::json serialisation of the evaluation results: every raw count under the published
// names (correct, wrong, missed, fp, tn) plus the derived percentages, so reports can be
// compared with golden/household0-baselines.json directly. Output only (results are never read
// back).
#pragma once

#include <nlohmann/json.hpp>

#include "streak/eval/evaluation.hpp"

namespace streak::eval {

void to_json(nlohmann::json& j, const EvaluationOptions& options);
void to_json(nlohmann::json& j, const OutcomeCounts& counts);
// {"predictor", "household", "options", "n_days", "n_samples", "n_evaluated_nodes",
//  "lookahead": [counts per k], "by_change_type": [[counts per change type] per k]}
void to_json(nlohmann::json& j, const EvaluationResult& result);

}  // namespace streak::eval
