// SPDX-License-Identifier: Apache-2.0
// c(t) = [sin(2 pi t / T), cos(2 pi t / T)] for T in kContextPeriodsMin.
#include "streak/model/time_context.hpp"

#include <cmath>
#include <numbers>

namespace streak::model {

Eigen::Matrix<double, kContext, 1> time_context(double time_min) {
  Eigen::Matrix<double, kContext, 1> context;
  for (std::size_t k = 0; k < kContextPeriodsMin.size(); ++k) {
    const double angle = 2.0 * std::numbers::pi * time_min / kContextPeriodsMin[k];
    const auto row = static_cast<Eigen::Index>(2 * k);
    context[row] = std::sin(angle);
    context[row + 1] = std::cos(angle);
  }
  return context;
}

}  // namespace streak::model
