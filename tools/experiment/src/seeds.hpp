// SPDX-License-Identifier: Apache-2.0
// The multi-seed layout of `streak-experiment run --seeds 1,2,3`: each seed is a complete
// single-seed experiment in OUT/seed_<s>/<strategy>/ (resumed per seed); the seed-free pieces
// (OUT/data, OUT/baselines, OUT/experiment.json) and the report over the seeds stay in OUT.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "streak/core/result.hpp"
#include "streak/experiment/experiment.hpp"
#include "streak/learn/seed.hpp"

namespace streak::experiment {

// One single-seed experiment of a run: its seed and the directory holding its strategies.
struct SeedRun {
  std::uint64_t seed = learn::kDefaultSeed;
  std::filesystem::path dir;
};

// Without --seeds: {--seed, OUT}; with --seeds: {s, OUT/seed_<s>} for each s in the order given.
std::vector<SeedRun> seed_runs(const RunOptions& options);

// kConfig if a seed is given twice.
Status validate_seeds(const std::vector<std::uint64_t>& seeds);

// "seed_<s>".
std::string seed_dir_name(std::uint64_t seed);

// The seed_<s> directory names in OUT, in seed order; empty for the single-seed layout.
std::vector<std::string> seed_dir_names(const std::filesystem::path& out_dir);

}  // namespace streak::experiment
