// SPDX-License-Identifier: Apache-2.0
// The validation protocol of `streak-experiment run --validation-days N`: hyperparameters are
// chosen on each household's last N training days, never on its test days. The split is made
// right after loading, so the test days are gone from memory before anything trains or scores.
#pragma once

#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "streak/core/result.hpp"
#include "streak/scene/dataset.hpp"

namespace streak::experiment {

// The household with its first (train - n) training days as training days and its last n
// training days as its evaluation (test) days; its real test days are dropped. n = 0 returns it
// unchanged. kConfig if n < 0 or n >= its number of training days (one must stay for training).
Result<scene::Household> validation_split(scene::Household household,
                                          std::int32_t n_validation_days);

// validation_split() on every household of the dataset, in place.
Status apply_validation_split(scene::Dataset& dataset, std::int32_t n_validation_days);

// Adds "validation_days": n to a settings document when n > 0, so a resume with another split
// is refused; without a split the key stays absent, as in runs made before the option existed.
void record_validation_split(nlohmann::json& settings, std::int32_t n_validation_days);

// The "validation_days" of a settings document (0 when absent).
std::int32_t recorded_validation_days(const nlohmann::json& settings);

// What a household is scored on: "test days" (n = 0), "last training day", "last n training
// days".
std::string evaluation_days_name(std::int32_t n_validation_days);

}  // namespace streak::experiment
