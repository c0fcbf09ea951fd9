// SPDX-License-Identifier: Apache-2.0
// What a strategy's results depend on, written to OUT/<strategy>/settings.json by the first run
// and checked by every later run into the same OUT: a rerun with other settings would silently
// mix two experiments, so it is refused with the list of differences. The dataset is named by
// fingerprints (FNV-1a over every sample), not by its path. Only the settings that affect the
// strategy count: finetuned ignores lambda and beta, the horizon only selects table columns.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "streak/experiment/experiment.hpp"
#include "streak/learn/strategy.hpp"
#include "streak/scene/dataset.hpp"

namespace streak::experiment {

// 16 hex digits: FNV-1a 64 over every train and test sample (time bits, before, after).
std::string household_fingerprint(const scene::Household& household);
// 16 hex digits over the vocabulary's ids, categories and initial parents.
std::string vocabulary_fingerprint(const scene::Vocabulary& vocabulary);

// The preset's config with the run's epochs, seed and overrides. kConfig for an unknown preset.
Result<learn::StrategyConfig> strategy_config(const RunOptions& options, const std::string& preset);

// The settings document of one strategy for the run's sessions (dataset household indices in
// session order).
nlohmann::json strategy_settings(const std::string& preset, const learn::StrategyConfig& config,
                                 const RunOptions& options, const scene::Dataset& dataset,
                                 const std::vector<std::int32_t>& session_households);

// Empty if wanted may continue stored after n_completed sessions (every key equal, the first
// n_completed sessions the same households with the same data); else a readable list of the
// differences.
std::string settings_mismatch(const nlohmann::json& stored, const nlohmann::json& wanted,
                              std::int32_t n_completed);

// The baselines' settings (threshold, vocabulary) and their per-household fingerprints.
nlohmann::json baseline_settings(const RunOptions& options, const scene::Dataset& dataset);

}  // namespace streak::experiment
