// SPDX-License-Identifier: Apache-2.0
// Construction of the dynamic mask and its list of evaluated rows.
#include "streak/model/dynamic_mask.hpp"

#include <utility>

#include "streak/core/check.hpp"

namespace streak::model {

DynamicMask DynamicMask::from_movable(const std::vector<bool>& movable) {
  const auto n = static_cast<Eigen::Index>(movable.size());
  STREAK_CHECK(n >= 1, "the mask needs at least one node");
  Matrix allowed = Matrix::Zero(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!movable[static_cast<std::size_t>(i)]) continue;
    allowed.row(i).setOnes();
    allowed(i, i) = 0;
  }
  return DynamicMask(std::move(allowed));
}

DynamicMask DynamicMask::from_matrix(const Matrix& allowed) {
  STREAK_CHECK(allowed.rows() >= 1 && allowed.rows() == allowed.cols(), "mask must be N x N");
  return DynamicMask((allowed.array() != 0).cast<std::uint8_t>().matrix());
}

DynamicMask::DynamicMask(Matrix allowed) : allowed_(std::move(allowed)) {
  const Eigen::Index n = allowed_.rows();
  evaluated_.assign(static_cast<std::size_t>(n), 0);
  for (Eigen::Index i = 0; i < n; ++i) {
    if ((allowed_.row(i).array() != 0).any()) {
      evaluated_[static_cast<std::size_t>(i)] = 1;
      evaluated_rows_.push_back(static_cast<std::int32_t>(i));
    }
  }
}

}  // namespace streak::model
