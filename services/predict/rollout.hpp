// SPDX-License-Identifier: Apache-2.0
// The predictor's rollout (algorithm.md sections 3 and 5): from one graph state G at tick time tau
// the GTM is rolled forward n_steps steps of dt. Step 0 takes the one-hot edges of G, step i > 0
// the previous step's output probabilities as soft edges; step i predicts the state at
// tau + (i + 1) dt, so that is the time it is given (the state at tau is the input of the sample
// whose target time is tau + dt). For each evaluated node the first step whose predicted parent
// (the decision rule's) differs from the node's parent in G is its predicted move:
// eval::FirstMoveScorer, the rule the evaluation scores. The rollout stops early once every
// evaluated node has moved, which cannot change the result.
#pragma once

#include <cstdint>
#include <vector>

#include "streak/core/result.hpp"
#include "streak/eval/first_move.hpp"
#include "streak/model/gtm.hpp"
#include "streak/scene/time_grid.hpp"
#include "streak/scene/types.hpp"

namespace streak::services {

struct RolloutOptions {
  std::int32_t n_steps = scene::kMaxLookahead;  // rollout steps of dt, 1 .. L, as evaluated
  double dt_min = scene::kDefaultDtMin;         // grid step in minutes
  eval::DecisionRule rule;                      // as evaluated (first_move.hpp)
};

// kConfig unless 1 <= n_steps <= scene::kMaxLookahead, dt_min > 0 and the rule is valid.
Status validate_rollout_options(const RolloutOptions& options);

using eval::PredictedMove;

// The predicted moves of the evaluated nodes for state (size N = model.n_nodes(), entries in
// [-1, N), validated by the caller) at tick time time_min, ordered by step then node. Runs at
// most options.n_steps forward passes (N x N edges each). options must be valid (checked).
std::vector<PredictedMove> rollout_moves(model::Gtm<float>& model, const scene::ParentVector& state,
                                         double time_min, const RolloutOptions& options);

}  // namespace streak::services
