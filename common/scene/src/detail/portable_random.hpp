// SPDX-License-Identifier: Apache-2.0
// Portable random numbers: std::mt19937_64's output sequence is fixed by the standard, but the
// std:: distributions are not, so uniform and normal variates are computed here by hand. The
// normal is Irwin-Hall (sum of 12 uniforms minus 6): plain arithmetic, no libm calls, identical
// everywhere, and close enough to Gaussian for routine-time noise.
#pragma once

#include <cstdint>
#include <random>

namespace streak::scene::detail {

class PortableRandom {
 public:
  explicit PortableRandom(std::uint64_t seed) : engine_(seed) {}

  // Uniform in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(engine_() >> 11U) * (1.0 / 9007199254740992.0); }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // Approximately normal with the given mean and standard deviation, within +-6 sd.
  double normal(double mean, double sd) {
    double sum = 0.0;
    for (int i = 0; i < 12; ++i) sum += uniform();
    return mean + sd * (sum - 6.0);
  }
  bool chance(double probability) { return uniform() < probability; }

 private:
  std::mt19937_64 engine_;
};

}  // namespace streak::scene::detail
