// SPDX-License-Identifier: Apache-2.0
// Test support only: the offline learning core over a whole dataset (one session per household,
// in order), the reference the multi-service tests must equal bit for bit, and the comparison of
// two memories. Header-only; the test links streak_learn.
#pragma once

#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "streak/learn/memory_store.hpp"
#include "streak/learn/model_mask.hpp"
#include "streak/learn/strategy.hpp"
#include "streak/scene/dataset.hpp"

namespace streak::testing {

struct OfflineLearning {
  learn::InMemoryStore memory;  // before the runner, which uses it
  std::unique_ptr<learn::StrategyRunner> runner;
};

// Runs `sessions` (households' training days, session k = the k-th) with config into out
// (ASSERTs that each session succeeds).
inline void learn_sessions_offline(const scene::Vocabulary& vocabulary,
                                   const std::vector<scene::Household>& sessions,
                                   const learn::StrategyConfig& config, OfflineLearning& out) {
  out.runner =
      std::make_unique<learn::StrategyRunner>(learn::model_mask(vocabulary), config, out.memory);
  std::vector<std::vector<learn::SessionSample>> samples;
  for (std::size_t k = 0; k < sessions.size(); ++k) {
    samples.push_back(learn::session_samples(sessions[k], static_cast<std::int32_t>(k)));
    ASSERT_TRUE(out.runner->run_session(samples).ok()) << "session " << k;
  }
}

// Every session of dataset, one per household in order.
inline void learn_offline(const scene::Dataset& dataset, const learn::StrategyConfig& config,
                          OfflineLearning& out) {
  learn_sessions_offline(dataset.vocabulary, dataset.households, config, out);
}

// The same samples kept, in the same order with the same ranks.
inline void expect_same_memory(const learn::MemoryStore& expected, const learn::MemoryStore& got) {
  auto want = learn::load_all(expected);
  auto have = learn::load_all(got);
  ASSERT_TRUE(want.ok() && have.ok());
  ASSERT_EQ(have->size(), want->size());
  for (std::size_t i = 0; i < have->size(); ++i) {
    EXPECT_EQ((*have)[i].key, (*want)[i].key);
    EXPECT_EQ((*have)[i].rank, (*want)[i].rank);
  }
}

}  // namespace streak::testing
