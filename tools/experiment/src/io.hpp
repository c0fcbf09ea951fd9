// SPDX-License-Identifier: Apache-2.0
// File helpers of streak-experiment: atomic writes (a per-process temporary file and a rename,
// so parallel processes writing the same merged report never interleave) and JSON reading.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "streak/core/atomic_file.hpp"
#include "streak/core/result.hpp"
#include "streak/eval/first_move.hpp"

namespace streak::experiment {

// write_file_atomically(path, doc.dump(1) + "\n").
Status write_json(const std::filesystem::path& path, const nlohmann::json& doc);
// kIo if the file cannot be read, kParse if it is not JSON.
Result<nlohmann::json> read_json(const std::filesystem::path& path);
// "1h02m", "12m05s", "42s".
std::string format_duration(double seconds);

// kConfig unless the --threads value is >= 0.
Status validate_threads(std::int32_t requested);
// kConfig unless the decision rule and every swept move ratio are valid (eval::validate_rule).
Status validate_rule_options(const eval::DecisionRule& rule, const std::vector<double>& sweep);
// Evaluation threads for a valid --threads value: n when n >= 1, one per core when 0.
std::int32_t evaluation_threads(std::int32_t requested);

}  // namespace streak::experiment
