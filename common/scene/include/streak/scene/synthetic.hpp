// SPDX-License-Identifier: Apache-2.0
// Synthetic households: a seeded generator of daily routines in a small scene (4 rooms plus
// outside, 12 furniture and appliance nodes, up to 16 movable objects). Each household has a
// persona (commuter, home worker, late riser) and a scene variant (which objects it has, where
// they live), so habits differ between households: real context drift for continual learning.
// Activities happen at habitual times with noise, some only on some days. The output is the
// compact layout of README form (b) and loads back through the normal, validating loader.
// Randomness is mt19937_64 output turned into numbers by hand (no std:: distributions), so the
// same seed gives byte-identical files with every standard library.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "streak/core/result.hpp"
#include "streak/scene/observation.hpp"
#include "streak/scene/types.hpp"

namespace streak::scene {

struct SyntheticConfig {
  std::int32_t n_households = 3;  // persona = household % 3; later ones shift habits in time
  std::int32_t n_train_days = 8;  // per household
  std::int32_t n_test_days = 2;   // per household
  std::uint64_t seed = 7;
};

// kConfig unless 1 <= n_households <= 100, 1 <= n_train_days <= 999, 0 <= n_test_days <= 999.
Status validate_synthetic_config(const SyntheticConfig& config);

struct SyntheticDay {
  Split split = Split::kTrain;
  std::int32_t index = 0;
  double first_time_min = 0.0;
  double last_time_min = 0.0;
  std::vector<Observation> rows;  // first rows at first_time_min, then changes; time, node order
};

struct SyntheticHousehold {
  std::vector<Node> nodes;         // household order (a subsequence of the vocabulary); movable set
  std::vector<SyntheticDay> days;  // train days, then test days
};

struct SyntheticDataset {
  std::vector<Node> vocabulary;  // union of the households' nodes, initial_parent as indices
  std::vector<SyntheticHousehold> households;
};

Result<SyntheticDataset> generate_synthetic_dataset(const SyntheticConfig& config);

// Generates and writes DIR/union_nodes.csv and DIR/householdK/{nodes.csv, days.csv,
// train/NNN.csv, test/NNN.csv}. kIo if a file cannot be written.
Status write_synthetic_dataset(const std::filesystem::path& dir, const SyntheticConfig& config);

}  // namespace streak::scene
