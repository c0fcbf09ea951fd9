// SPDX-License-Identifier: Apache-2.0
// The time grid every part of STREAK shares: samples every dt minutes (graph service, dataset
// loader), rollouts of up to L steps on that grid (evaluation, predict), and the horizons the
// tables and predictions are given at, 10, 20, ..., 120 minutes (lookahead 1..L at dt = 10).
#pragma once

#include <cstddef>
#include <cstdint>

#include "streak/core/result.hpp"

namespace streak::scene {

inline constexpr double kDefaultDtMin = 10.0;
inline constexpr std::int32_t kMaxLookahead = 12;  // L: 12 x 10 min = 120 min

// A horizon of the tables and predictions: a whole number of default grid steps, 1..L.
class Horizon {
 public:
  static constexpr auto kStepMin = static_cast<std::int32_t>(kDefaultDtMin);
  static constexpr std::int32_t kMaxMin = kStepMin * kMaxLookahead;

  // kConfig unless minutes is 10, 20, ..., 120.
  static Result<Horizon> from_minutes(std::int32_t minutes);

  Horizon() = default;  // the shortest, 10 min
  std::int32_t minutes() const { return minutes_; }
  // 0-based lookahead: the index into the evaluation's per-lookahead counts.
  std::size_t index() const { return static_cast<std::size_t>(minutes_ / kStepMin - 1); }

 private:
  explicit Horizon(std::int32_t minutes) : minutes_(minutes) {}
  std::int32_t minutes_ = kStepMin;
};

}  // namespace streak::scene
