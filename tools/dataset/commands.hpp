// SPDX-License-Identifier: Apache-2.0
// The subcommands of streak-dataset; each returns the process exit code and prints its own
// errors to stderr.
#pragma once

#include <cstdint>
#include <string>

#include "streak/scene/dataset.hpp"
#include "streak/scene/synthetic.hpp"

namespace streak::tools {

// Per household: nodes, movable nodes, train/test days and samples, moves (change rows).
Status run_stats(const std::string& dir, scene::DatasetForm form, bool json);
// Loads everything; prints OK or the first error.
Status run_validate(const std::string& dir, scene::DatasetForm form);
// Writes a synthetic compact dataset to dir.
Status run_synth(const std::string& dir, const scene::SyntheticConfig& config);

}  // namespace streak::tools
