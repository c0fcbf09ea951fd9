// SPDX-License-Identifier: Apache-2.0
// How the continual-learning code names and passes training samples (algorithm.md section 4): a
// learning session LS_k is the training data D_k of one household, its samples in stream order
// (day by day, time order). A SampleKey says where a sample came from (session, training day,
// index in the day); it orders samples in stream order within a session and across sessions,
// and it is what checkpoints and the buffer store record. A SessionSample is a key plus a
// non-owning pointer to the sample (owned by the Dataset or by the memory store's copy).
#pragma once

#include <compare>
#include <cstdint>
#include <vector>

#include "streak/scene/dataset.hpp"
#include "streak/scene/types.hpp"

namespace streak::learn {

struct SampleKey {
  std::int32_t session = 0;  // learning session j (index into the run's household order)
  std::int32_t day = 0;      // Day::index (the day file's number; a live day's in its household)
  std::int32_t index = 0;    // position of the sample in Day::samples (0-based)

  // (session, day, index): stream order.
  friend auto operator<=>(const SampleKey&, const SampleKey&) = default;
};

struct SessionSample {
  SampleKey key;
  const scene::Sample* sample = nullptr;  // never null; owner outlives every use
  // Given to a training order: the buffer weight (1 for D_k). In a TrainingOrder: the factor on
  // this step's L_model (replay.hpp). float: what the DDS training set carries.
  float weight = 1.0f;
};

// D_session: every training sample of household, in stream order, keyed with session.
std::vector<SessionSample> session_samples(const scene::Household& household, std::int32_t session);

// The sample a key names in household's training days, or nullptr if the key is out of range.
const scene::Sample* find_sample(const scene::Household& household, const SampleKey& key);

}  // namespace streak::learn
