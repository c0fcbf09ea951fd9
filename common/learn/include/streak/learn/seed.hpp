// SPDX-License-Identifier: Apache-2.0
// The run seed's one default. A run's seed drives the model initialisation, the joint and shuffled
// training orders and random buffer selection; the trainer, the buffer (which must pick what the
// trainer would), the experiment and the launcher all start from this value.
#pragma once

#include <cstdint>

namespace streak::learn {

inline constexpr std::uint64_t kDefaultSeed = 1;

}  // namespace streak::learn
