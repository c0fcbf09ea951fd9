// SPDX-License-Identifier: Apache-2.0
// Conversions between parent vectors and edge distributions shared by predictors and the
// evaluation.
#include "streak/eval/predictor.hpp"

#include "streak/core/check.hpp"

namespace streak::eval {

Eigen::MatrixXf edges_from_parents(const scene::ParentVector& parents) {
  const auto n = static_cast<Eigen::Index>(parents.size());
  Eigen::MatrixXf edges = Eigen::MatrixXf::Zero(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const scene::NodeIndex parent = parents[static_cast<std::size_t>(i)];
    if (parent == scene::kNoParent) continue;
    STREAK_CHECK(parent >= 0 && parent < n, "edges_from_parents: parent index out of range");
    edges(i, parent) = 1.0f;
  }
  return edges;
}

scene::NodeIndex row_argmax(const Eigen::MatrixXf& m, Eigen::Index row) {
  STREAK_CHECK(row >= 0 && row < m.rows() && m.cols() > 0, "row_argmax: row out of range");
  Eigen::Index best = 0;
  float best_value = m(row, 0);
  for (Eigen::Index j = 1; j < m.cols(); ++j) {
    const float value = m(row, j);
    if (value > best_value) {  // strict: the first maximum wins
      best_value = value;
      best = j;
    }
  }
  return static_cast<scene::NodeIndex>(best);
}

}  // namespace streak::eval
