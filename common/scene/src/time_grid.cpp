// SPDX-License-Identifier: Apache-2.0
// Horizon validation (see time_grid.hpp).
#include "streak/scene/time_grid.hpp"

namespace streak::scene {

Result<Horizon> Horizon::from_minutes(std::int32_t minutes) {
  if (minutes < kStepMin || minutes > kMaxMin || minutes % kStepMin != 0) {
    return make_error(ErrorCode::kConfig, "--horizon-min must be {}, {}, ..., {}, got {}", kStepMin,
                      2 * kStepMin, kMaxMin, minutes);
  }
  return Horizon(minutes);
}

}  // namespace streak::scene
