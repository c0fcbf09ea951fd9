// SPDX-License-Identifier: Apache-2.0
// The dynamic mask D (algorithm.md section 1): D[i][j] = 1 iff node i may move and j != i. Rows
// with an allowed entry are the "evaluated" nodes: only they are predicted (softmax over their
// allowed j), scored and trained; every other row copies the input edges.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace streak::model {

class DynamicMask {
 public:
  using Matrix = Eigen::Matrix<std::uint8_t, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

  // The spec's mask: D[i][j] = movable[i] && j != i. movable has size N >= 1.
  static DynamicMask from_movable(const std::vector<bool>& movable);
  // Any N x N 0/1 matrix (non-zero = allowed). A row with allowed entries is evaluated.
  static DynamicMask from_matrix(const Matrix& allowed);

  std::int32_t n_nodes() const { return static_cast<std::int32_t>(allowed_.rows()); }
  bool allowed(std::int32_t i, std::int32_t j) const { return allowed_(i, j) != 0; }
  bool evaluated(std::int32_t i) const { return evaluated_[static_cast<std::size_t>(i)] != 0; }
  // Evaluated node indices in increasing order; n_evaluated() of them.
  const std::vector<std::int32_t>& evaluated_rows() const { return evaluated_rows_; }
  std::int32_t n_evaluated() const { return static_cast<std::int32_t>(evaluated_rows_.size()); }
  const Matrix& matrix() const { return allowed_; }  // N x N

 private:
  explicit DynamicMask(Matrix allowed);

  Matrix allowed_;                            // N x N, 0/1
  std::vector<std::uint8_t> evaluated_;       // N
  std::vector<std::int32_t> evaluated_rows_;  // n_evaluated
};

}  // namespace streak::model
