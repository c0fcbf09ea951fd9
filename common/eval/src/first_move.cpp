// SPDX-License-Identifier: Apache-2.0
// The first-move rule of a rollout (see first_move.hpp).
#include "streak/eval/first_move.hpp"

#include <cmath>

#include "streak/core/check.hpp"
#include "streak/eval/predictor.hpp"

namespace streak::eval {

Status validate_threshold(double threshold) {
  if (!(threshold >= 0.0 && threshold < 1.0)) {
    return make_error(ErrorCode::kConfig, "the threshold must be in [0, 1), got {}", threshold);
  }
  return ok_status();
}

Status validate_rule(const DecisionRule& rule) {
  if (!(std::isfinite(rule.move_ratio) && rule.move_ratio > 0.0)) {
    return make_error(ErrorCode::kConfig, "the move ratio must be finite and > 0, got {}",
                      rule.move_ratio);
  }
  return validate_threshold(rule.threshold);
}

namespace {

// The most probable location of `row` other than `excluded`, the first on ties.
scene::NodeIndex argmax_other(const Eigen::MatrixXf& probabilities, Eigen::Index row,
                              scene::NodeIndex excluded) {
  scene::NodeIndex best = excluded == 0 ? 1 : 0;
  for (Eigen::Index j = best + 1; j < probabilities.cols(); ++j) {
    if (j != excluded && probabilities(row, j) > probabilities(row, best)) {
      best = static_cast<scene::NodeIndex>(j);
    }
  }
  return best;
}

}  // namespace

FirstMoveScorer::FirstMoveScorer(std::vector<scene::NodeIndex> rows, DecisionRule rule)
    : rows_(std::move(rows)), rule_(rule), start_(rows_.size(), 0), moves_(rows_.size()) {
  STREAK_CHECK(validate_rule(rule_).ok(), "FirstMoveScorer: invalid decision rule");
}

void FirstMoveScorer::start(const scene::ParentVector& state) {
  for (std::size_t e = 0; e < rows_.size(); ++e) {
    start_[e] = location_of(state[static_cast<std::size_t>(rows_[e])]);
    moves_[e].reset();
  }
  n_open_ = rows_.size();
}

void FirstMoveScorer::score(const Eigen::MatrixXf& probabilities, std::int32_t step) {
  const bool paper_rule = rule_.move_ratio == 1.0;
  STREAK_CHECK(paper_rule || probabilities.cols() > 1, "FirstMoveScorer: one location only");
  for (std::size_t e = 0; e < rows_.size(); ++e) {
    if (moves_[e]) continue;
    const Eigen::Index row = rows_[e];
    scene::NodeIndex location = 0;
    bool moved = false;
    if (paper_rule) {
      location = row_argmax(probabilities, row);
      moved = location != start_[e];
    } else {
      location = argmax_other(probabilities, row, start_[e]);
      moved = static_cast<double>(probabilities(row, location)) >=
              rule_.move_ratio * static_cast<double>(probabilities(row, start_[e]));
    }
    const float probability = probabilities(row, location);
    if (moved && static_cast<double>(probability) > rule_.threshold) {
      moves_[e] = FirstMove{step, location, probability};
      --n_open_;
    }
  }
}

}  // namespace streak::eval
