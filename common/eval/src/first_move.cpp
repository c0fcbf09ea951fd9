// SPDX-License-Identifier: Apache-2.0
// The first-move rule of a rollout (see first_move.hpp).
#include "streak/eval/first_move.hpp"

#include "streak/core/check.hpp"
#include "streak/eval/predictor.hpp"

namespace streak::eval {

Status validate_threshold(double threshold) {
  if (!(threshold >= 0.0 && threshold < 1.0)) {
    return make_error(ErrorCode::kConfig, "the threshold must be in [0, 1), got {}", threshold);
  }
  return ok_status();
}

FirstMoveScorer::FirstMoveScorer(std::vector<scene::NodeIndex> rows, double threshold)
    : rows_(std::move(rows)), threshold_(threshold), start_(rows_.size(), 0), moves_(rows_.size()) {
  STREAK_CHECK(validate_threshold(threshold_).ok(), "FirstMoveScorer: invalid threshold");
}

void FirstMoveScorer::start(const scene::ParentVector& state) {
  for (std::size_t e = 0; e < rows_.size(); ++e) {
    start_[e] = location_of(state[static_cast<std::size_t>(rows_[e])]);
    moves_[e].reset();
  }
  n_open_ = rows_.size();
}

void FirstMoveScorer::score(const Eigen::MatrixXf& probabilities, std::int32_t step) {
  for (std::size_t e = 0; e < rows_.size(); ++e) {
    if (moves_[e]) continue;
    const scene::NodeIndex location = row_argmax(probabilities, rows_[e]);
    const float probability = probabilities(rows_[e], location);
    if (location != start_[e] && static_cast<double>(probability) > threshold_) {
      moves_[e] = FirstMove{step, location, probability};
      --n_open_;
    }
  }
}

}  // namespace streak::eval
