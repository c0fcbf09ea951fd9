// SPDX-License-Identifier: Apache-2.0
// Where the memory buffer's kept samples live. Curation (curation.hpp) decides what to keep; a
// MemoryStore only holds it: per past session its source size |D_j| and its kept samples (a copy
// of each sample, with its key, weight and rank). The buffer service backs this interface with
// SQLite; InMemoryStore is the in-process implementation the experiment runner and tests use.
// Expected failures (I/O, SQLite) come back as Errors; a store holds each session at most once.
#pragma once

#include <cstdint>
#include <map>
#include <vector>

#include "streak/core/result.hpp"
#include "streak/learn/session_sample.hpp"
#include "streak/scene/types.hpp"

namespace streak::learn {

struct MemorySample {
  SampleKey key;          // source session, day, index in day
  double weight = 0.0;    // buffer_weight at the last rebuild
  std::int32_t rank = 0;  // 0 = nearest the session's mean feature at the last rebuild
  scene::Sample sample;   // a copy: the store owns it
};

struct MemorySession {
  std::int32_t session = 0;
  std::int64_t n_source = 0;  // |D_j|, the full session size the quota is computed from
};

class MemoryStore {
 public:
  virtual ~MemoryStore() = default;

  // Every session held, ascending by session.
  virtual Result<std::vector<MemorySession>> list_sessions() const = 0;
  // The kept samples of a session, in key (stream) order; kState if the session is not held.
  virtual Result<std::vector<MemorySample>> load_session(std::int32_t session) const = 0;
  // Replaces (or adds) a session: its info and its kept samples (any order; stored in key order).
  // Every sample's key.session must equal info.session (kValidation otherwise).
  virtual Status replace_session(const MemorySession& info, std::vector<MemorySample> samples) = 0;
  // Forgets everything.
  virtual Status clear() = 0;
};

class InMemoryStore final : public MemoryStore {
 public:
  Result<std::vector<MemorySession>> list_sessions() const override;
  Result<std::vector<MemorySample>> load_session(std::int32_t session) const override;
  Status replace_session(const MemorySession& info, std::vector<MemorySample> samples) override;
  Status clear() override;

 private:
  struct Entry {
    MemorySession info;
    std::vector<MemorySample> samples;  // key order
  };
  std::map<std::int32_t, Entry> sessions_;
};

// Every kept sample of every session in the store, sessions ascending, each in key order.
Result<std::vector<MemorySample>> load_all(const MemoryStore& store);

}  // namespace streak::learn
