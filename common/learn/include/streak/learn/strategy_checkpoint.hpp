// SPDX-License-Identifier: Apache-2.0
// A strategy's state after a learning session, so a run resumes after its last completed
// session with bitwise identical results. Two files per session, written with a temporary file
// and a rename each, the JSON last (it is the commit marker: a checkpoint without it is
// incomplete):
//
//   <base>.ckpt  model checkpoint (model/checkpoint.hpp, version 1): "params", "adam_m"/"adam_v"
//                with the Adam step, and for STREAK "fisher" and "anchor" once consolidated.
//   <base>.json  {"format": "streak-strategy-checkpoint", "version": 1, "strategy": "streak",
//                 "session": k, "model_file": "<base name>.ckpt", "metadata": {...caller's...},
//                 "memory": {"sessions": [{"session", "n_source"}],
//                            "samples": [{"session", "day", "index", "weight", "rank"}]}}
//
// The memory lists keys, not samples: restoring looks each sample up in the dataset.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "streak/core/result.hpp"
#include "streak/learn/memory_store.hpp"
#include "streak/learn/session_sample.hpp"
#include "streak/model/checkpoint.hpp"

namespace streak::learn {

inline constexpr std::int32_t kStrategyCheckpointVersion = 1;

struct MemoryRecord {
  SampleKey key;
  double weight = 0.0;
  std::int32_t rank = 0;
};

struct StrategyCheckpoint {
  std::string strategy;                                // strategy_name()
  std::int32_t session = -1;                           // last completed session k
  model::Checkpoint model;                             // params, Adam, Fisher + anchor
  std::vector<MemorySession> memory_sessions;          // ascending
  std::vector<MemoryRecord> memory;                    // key order
  nlohmann::json metadata = nlohmann::json::object();  // free-form, for the caller
};

// <base>.ckpt and <base>.json for base = DIR/session_K (no extension). Errors: kIo, kValidation.
Status save_strategy_checkpoint(const std::filesystem::path& base,
                                const StrategyCheckpoint& checkpoint);
// Reads both files. Errors: kIo (missing file), kParse (malformed JSON, wrong format/version),
// or the model checkpoint's errors.
Result<StrategyCheckpoint> load_strategy_checkpoint(const std::filesystem::path& base);

// base with ".ckpt" / ".json" appended (base may contain dots).
std::filesystem::path checkpoint_model_path(const std::filesystem::path& base);
std::filesystem::path checkpoint_json_path(const std::filesystem::path& base);

}  // namespace streak::learn
