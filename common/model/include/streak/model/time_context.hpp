// SPDX-License-Identifier: Apache-2.0
// The GTM's time context c(t) (algorithm.md section 3): a fixed sinusoidal encoding of the grid
// time in minutes, the same for every node pair of a sample.
#pragma once

#include <array>

#include <Eigen/Core>

#include "streak/model/param_layout.hpp"

namespace streak::model {

// Periods T in minutes, in the order they appear in c(t).
inline constexpr std::array<double, kContext / 2> kContextPeriodsMin = {10.0,  30.0,  60.0,  180.0,
                                                                        360.0, 720.0, 1440.0};

// c(t), 14 x 1: for each period T above, in that order, the pair [sin(2 pi t / T), cos(2 pi t / T)]
// (c[2k] = sin, c[2k+1] = cos for the k-th period). t in minutes; any real value (t may exceed
// 1440). Computed in double.
Eigen::Matrix<double, kContext, 1> time_context(double time_min);

}  // namespace streak::model
