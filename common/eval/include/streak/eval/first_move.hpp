// SPDX-License-Identifier: Apache-2.0
// The first-move rule of a rollout, the one the evaluation scores, the predict service publishes
// and its online scorer scores (algorithm.md section 5, the published confidence path
// results[threshold]): a node's predicted move is the first rollout step at which the decision
// rule predicts a parent other than the node's location at the rollout's start, with a
// probability above the threshold; once found it is never revised (a node that moves away at
// step 1 and back at step 2 keeps its step-1 destination).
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

// Which parent a rollout step predicts for a node, and so whether the node moves.
//  - move_ratio 1, the paper's rule: the row argmax (the first on ties); a move when it is not
//    the start location. It moves a node only when another parent beats the current one.
//  - move_ratio r != 1: the most probable location other than the start (the first on ties) is a
//    move when its probability is at least r times the start location's. r < 1 predicts more
//    moves (a mug at 0.6 on the table and 0.4 on the sink moves at r <= 2/3), r > 1 fewer.
// Either way a move counts only if its probability exceeds threshold.
struct DecisionRule {
  double move_ratio = 1.0;
  double threshold = 0.0;
  friend bool operator==(const DecisionRule&, const DecisionRule&) = default;
};

// kConfig unless move_ratio is finite and > 0 and validate_threshold(threshold).
Status validate_rule(const DecisionRule& rule);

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
  // rows: the evaluated nodes, ascending; rule as validate_rule accepts.
  FirstMoveScorer(std::vector<scene::NodeIndex> rows, DecisionRule rule);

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
  DecisionRule rule_;
  std::vector<scene::NodeIndex> start_;
  std::vector<std::optional<FirstMove>> moves_;
  std::size_t n_open_ = 0;
};

}  // namespace streak::eval
