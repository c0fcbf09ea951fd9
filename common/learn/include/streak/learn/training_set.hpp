// SPDX-License-Identifier: Apache-2.0
// What a learning session LS_k trains on: the one rule both sides of the DDS wire follow. The
// offline StrategyRunner composes the set from the dataset and its memory store, the buffer
// service composes it from SQLite and publishes it, and the trainer splits the received list back
// into D_k and the rest.
//
//   finetuned: D_k.
//   joint:     D_k and D_0..D_{k-1}, every weight 1.
//   streak:    D_k and the memory M_{k-1}, each kept sample with its buffer weight.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "streak/learn/memory_store.hpp"
#include "streak/learn/session_sample.hpp"
#include "streak/learn/training_order.hpp"

namespace streak::learn {

// Non-owning: the samples stay with their owners, which must outlive the set.
struct TrainingSet {
  std::vector<SessionSample> fresh;   // D_k
  std::vector<SessionSample> others;  // joint: D_0..D_{k-1}; streak: M_{k-1}; finetuned: none

  // What a strategy draws on besides D_k, so that a caller loads only that.
  static bool draws_on_memory(Strategy strategy) { return strategy == Strategy::kStreak; }
  static bool draws_on_past_sessions(Strategy strategy) { return strategy == Strategy::kJoint; }

  // fresh = D_k as given; past_sessions = D_0..D_{k-1}; memory = M_{k-1} (load_all order). The
  // sources the strategy does not draw on are not read.
  static TrainingSet compose(Strategy strategy, std::span<const SessionSample> fresh,
                             std::span<const std::vector<SessionSample>> past_sessions,
                             std::span<const MemorySample> memory);
  // A set that arrived as one list (the buffer's chunks, any order): D_k = the samples of
  // session, the others the rest, both in key order (the order compose gives them from a store).
  static TrainingSet split(std::int32_t session, std::span<const SessionSample> samples);

  // D_k, then the others.
  std::vector<SessionSample> all() const;
};

}  // namespace streak::learn
