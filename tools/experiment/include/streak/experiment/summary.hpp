// SPDX-License-Identifier: Apache-2.0
// `streak-experiment summarize OUT...`: what a hyperparameter sweep over many run directories is
// compared by. One row per (run directory, strategy), each single- or multi-seed, with per
// session k: the mean Moved Correct over households 0..k, the newest household's Moved Correct,
// the backward transfer BWT_k = mean over j < k of (MC_{k,j} - MC_{j,j}), and after the last
// session Unmoved Correct and Moved Missed; every value as mean ± sd (sample sd) over the seeds.
// Rows are sorted by the last session's mean Moved Correct, best first, and show the settings
// that differ between rows.
#pragma once

#include <cstdint>
#include <filesystem>
#include <ostream>
#include <vector>

#include "streak/core/result.hpp"

namespace streak::experiment {

struct SummarizeOptions {
  std::vector<std::filesystem::path> out_dirs;
  std::int32_t horizon_min = 10;
  bool json = false;  // JSON instead of Markdown
};

// Prints the summary. kConfig for a bad horizon or no directory; kIo if a directory holds no
// results or none holds strategy results; the results files' parse errors.
Status summarize_runs(const SummarizeOptions& options, std::ostream& out);

}  // namespace streak::experiment
