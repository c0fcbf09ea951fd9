// SPDX-License-Identifier: Apache-2.0
// The model-version rule of streak/train/model (model.idl), for both sides of the wire: the
// model trained through learning session k is version k + 1; version 0 is the untrained model
// (no session yet, k = -1).
#pragma once

#include <cstdint>

namespace streak::dds {

// The version of the model trained through `session` (-1: the untrained model, version 0).
constexpr std::int64_t model_version_for(std::int64_t session) { return session + 1; }

// Whether a snapshot's version is its session's (the trainer never publishes another).
constexpr bool is_version_of(std::int64_t version, std::int64_t session) {
  return version == model_version_for(session);
}

// Why a snapshot that breaks the rule is refused.
inline constexpr const char* kModelVersionRule = "a model's version is its session + 1";

}  // namespace streak::dds
