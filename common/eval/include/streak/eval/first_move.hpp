// SPDX-License-Identifier: Apache-2.0
// The first-move rule of a rollout, the one the evaluation scores and the predict service
// publishes (algorithm.md section 5, the published confidence path results[threshold]): a node's
// predicted move is the first rollout step whose argmax parent differs from the node's location
// at the rollout's start AND whose probability exceeds the threshold; once found it is never
// revised (a node that moves away at step 1 and back at step 2 keeps its step-1 destination).
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "streak/core/result.hpp"
#include "streak/scene/types.hpp"

namespace streak::eval {

// kConfig unless 0 <= threshold < 1.
Status validate_threshold(double threshold);

struct FirstMove {
  std::int32_t step = 0;  // 0-based rollout step
  scene::NodeIndex location = 0;
  float probability = 0.0F;  // of that location at that step
};

// A rollout's first move of one node, as the predict service publishes it and the online scorer
// (prequential_scorer.hpp) scores it: node moves from `from` (its parent at the rollout's start)
// to `to` first at `step`.
struct PredictedMove {
  scene::NodeIndex node = 0;
  scene::NodeIndex from = scene::kNoParent;
  scene::NodeIndex to = scene::kNoParent;
  float probability = 0.0F;  // the predictor's p(parent = to) at that step
  std::int32_t step = 0;     // 0 = within dt; minutes ahead = (step + 1) dt
};

class FirstMoveScorer {
 public:
  // rows: the evaluated nodes, ascending; threshold as validate_threshold accepts.
  FirstMoveScorer(std::vector<scene::NodeIndex> rows, double threshold);

  // A new rollout from state (size N): every row open, at its location in state (a root's is 0,
  // as torch.argmax reads an all-zero row).
  void start(const scene::ParentVector& state);
  // Scores rollout step `step`'s output (N x N, row i = the distribution of i's parent).
  void score(const Eigen::MatrixXf& probabilities, std::int32_t step);

  std::span<const scene::NodeIndex> rows() const { return rows_; }
  scene::NodeIndex start_location(std::size_t e) const { return start_[e]; }
  // Row e's first move, if it has one yet.
  const std::optional<FirstMove>& move(std::size_t e) const { return moves_[e]; }
  // Rows without a move yet.
  std::size_t n_open() const { return n_open_; }

 private:
  std::vector<scene::NodeIndex> rows_;
  double threshold_;
  std::vector<scene::NodeIndex> start_;
  std::vector<std::optional<FirstMove>> moves_;
  std::size_t n_open_ = 0;
};

}  // namespace streak::eval
