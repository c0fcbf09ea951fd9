// SPDX-License-Identifier: Apache-2.0
// Conversions between parent vectors (streak::scene::ParentVector) and the GTM's dense N x N edge
// matrices: one-hot edges for training and step 0 of a rollout, argmax of the output
// probabilities for inference (algorithm.md section 3: predicted parent = argmax of p).
#pragma once

#include <cstdint>

#include <Eigen/Core>

#include "streak/core/check.hpp"
#include "streak/scene/types.hpp"

namespace streak::model {

// edges (N x N, resized) = one-hot adjacency: edges(i, parents[i]) = 1, rows of roots all zero.
// parents has size N; every entry is kNoParent or in [0, N).
template <class Scalar>
void one_hot_edges(const scene::ParentVector& parents,
                   Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>& edges) {
  const auto n = static_cast<Eigen::Index>(parents.size());
  edges.setZero(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const scene::NodeIndex parent = parents[static_cast<std::size_t>(i)];
    if (parent == scene::kNoParent) continue;
    STREAK_CHECK(parent >= 0 && parent < n, "parent index outside the vocabulary");
    edges(i, parent) = Scalar(1);
  }
}

template <class Scalar>
Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic> one_hot_edges(
    const scene::ParentVector& parents) {
  Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic> edges;
  one_hot_edges(parents, edges);
  return edges;
}

// Row-wise argmax of probabilities (N x N): the first j with the largest value; kNoParent for a
// row without a positive entry (a root's copied input row). Size N.
template <class Derived>
scene::ParentVector predicted_parents(const Eigen::MatrixBase<Derived>& probabilities) {
  STREAK_CHECK(probabilities.rows() == probabilities.cols(), "probabilities must be N x N");
  scene::ParentVector parents(static_cast<std::size_t>(probabilities.rows()), scene::kNoParent);
  for (Eigen::Index i = 0; i < probabilities.rows(); ++i) {
    Eigen::Index best = 0;
    const auto value = probabilities.row(i).maxCoeff(&best);  // first maximum
    if (value > 0) parents[static_cast<std::size_t>(i)] = static_cast<scene::NodeIndex>(best);
  }
  return parents;
}

}  // namespace streak::model
