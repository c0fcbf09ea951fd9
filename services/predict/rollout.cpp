// SPDX-License-Identifier: Apache-2.0
// The predictor's rollout (see rollout.hpp).
#include "rollout.hpp"

#include "streak/core/check.hpp"
#include "streak/model/edges.hpp"

namespace streak::services {

Status validate_rollout_options(const RolloutOptions& options) {
  if (options.n_steps < 1 || options.n_steps > scene::kMaxLookahead) {
    return make_error(ErrorCode::kConfig, "n_steps {} outside 1..{}", options.n_steps,
                      scene::kMaxLookahead);
  }
  if (!(options.dt_min > 0.0)) return make_error(ErrorCode::kConfig, "dt must be > 0");
  if (!(options.threshold >= 0.0 && options.threshold < 1.0)) {
    return make_error(ErrorCode::kConfig, "threshold {} outside [0, 1)", options.threshold);
  }
  return ok_status();
}

std::vector<PredictedMove> rollout_moves(model::Gtm<float>& model, const scene::ParentVector& state,
                                         double time_min, const RolloutOptions& options) {
  STREAK_CHECK(static_cast<std::int32_t>(state.size()) == model.n_nodes(),
               "state must have N entries");
  STREAK_CHECK(validate_rollout_options(options).ok(), "rollout options must be valid");
  const std::vector<std::int32_t>& rows = model.mask().evaluated_rows();
  std::vector<std::uint8_t> moved(state.size(), 0);
  std::size_t n_open = rows.size();
  std::vector<PredictedMove> moves;

  Eigen::MatrixXf edges = model::one_hot_edges<float>(state);  // N x N
  for (std::int32_t step = 0; step < options.n_steps && n_open > 0; ++step) {
    const double step_time = time_min + (step + 1) * options.dt_min;
    const model::GtmOutput<float>& out = model.forward(edges, step_time);
    for (const std::int32_t i : rows) {
      if (moved[static_cast<std::size_t>(i)] != 0) continue;
      Eigen::Index best = 0;
      const float p = out.probabilities.row(i).maxCoeff(&best);  // first maximum, as the eval
      const scene::NodeIndex current = state[static_cast<std::size_t>(i)];
      if (best == current || !(p > options.threshold)) continue;
      moves.push_back({i, current, static_cast<scene::NodeIndex>(best), p, step});
      moved[static_cast<std::size_t>(i)] = 1;
      --n_open;
    }
    if (step + 1 < options.n_steps) edges = out.probabilities;  // soft edges for the next step
  }
  return moves;
}

}  // namespace streak::services
