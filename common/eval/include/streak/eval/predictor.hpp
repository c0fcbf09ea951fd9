// SPDX-License-Identifier: Apache-2.0
// The one interface every relocation predictor offers to the evaluation (algorithm.md section 5):
// the learned GTM and the training-free baselines alike map the current edge distribution and
// the grid time to the distribution of every node's parent one step (dt) later. The evaluation
// rolls a predictor forward by feeding its own output back as edges, so the same code scores
// models and baselines. Also the one-hot edges of a parent vector and the row argmax that turns
// a distribution back into parents.
#pragma once

#include <cstdint>
#include <string>

#include <Eigen/Core>

#include "streak/scene/types.hpp"

namespace streak::eval {

class RelocationPredictor {
 public:
  virtual ~RelocationPredictor() = default;

  // A short stable name for reports ("LastSeen", "GTM", ...).
  virtual std::string name() const = 0;

  // edges: N x N, rows = child, columns = parent; one-hot at a rollout's first step, the previous
  // output (probabilities, float32) afterwards. time_min: grid time t of the predicted state
  // (minutes since midnight of the day, may exceed 1440). Returns N x N: row i is the
  // distribution of parent_t(i) for the evaluated nodes; rows of the other nodes copy the input.
  virtual Eigen::MatrixXf step(const Eigen::MatrixXf& edges, double time_min) = 0;
};

// N x N one-hot adjacency E of a parent vector (size N): E(i, parent[i]) = 1; rows of roots
// (kNoParent) stay zero. Aborts on a parent outside 0..N-1.
Eigen::MatrixXf edges_from_parents(const scene::ParentVector& parents);

// Index of the first maximum of row `row` of an R x C matrix (torch.argmax: ties go to the lowest
// column; a row of zeros gives 0, as for a root in the published code).
scene::NodeIndex row_argmax(const Eigen::MatrixXf& m, Eigen::Index row);

// The location torch.argmax reads from a one-hot row: the parent, or 0 for a root.
inline scene::NodeIndex location_of(scene::NodeIndex parent) {
  return parent == scene::kNoParent ? 0 : parent;
}

}  // namespace streak::eval
