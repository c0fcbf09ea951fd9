// SPDX-License-Identifier: Apache-2.0
// The predictor's rollout (see rollout.hpp).
#include "rollout.hpp"

#include <algorithm>

#include "streak/core/check.hpp"
#include "streak/eval/first_move.hpp"
#include "streak/model/edges.hpp"

namespace streak::services {

Status validate_rollout_options(const RolloutOptions& options) {
  if (options.n_steps < 1 || options.n_steps > scene::kMaxLookahead) {
    return make_error(ErrorCode::kConfig, "n_steps {} outside 1..{}", options.n_steps,
                      scene::kMaxLookahead);
  }
  if (!(options.dt_min > 0.0)) return make_error(ErrorCode::kConfig, "dt must be > 0");
  return eval::validate_rule(options.rule);
}

std::vector<PredictedMove> rollout_moves(model::Gtm<float>& model, const scene::ParentVector& state,
                                         double time_min, const RolloutOptions& options) {
  STREAK_CHECK(static_cast<std::int32_t>(state.size()) == model.n_nodes(),
               "state must have N entries");
  STREAK_CHECK(validate_rollout_options(options).ok(), "rollout options must be valid");
  eval::FirstMoveScorer first_moves(model.mask().evaluated_rows(), options.rule);
  first_moves.start(state);

  Eigen::MatrixXf edges = model::one_hot_edges<float>(state);  // N x N
  for (std::int32_t step = 0; step < options.n_steps && first_moves.n_open() > 0; ++step) {
    const double step_time = time_min + (step + 1) * options.dt_min;
    edges = model.forward(edges, step_time).probabilities;  // the next step's soft edges
    first_moves.score(edges, step);
  }
  std::vector<PredictedMove> moves;
  for (std::size_t e = 0; e < first_moves.rows().size(); ++e) {
    if (const auto& move = first_moves.move(e)) {
      const scene::NodeIndex node = first_moves.rows()[e];
      moves.push_back({node, state[static_cast<std::size_t>(node)], move->location,
                       move->probability, move->step});
    }
  }
  std::stable_sort(moves.begin(), moves.end(),
                   [](const PredictedMove& a, const PredictedMove& b) { return a.step < b.step; });
  return moves;
}

}  // namespace streak::services
