// SPDX-License-Identifier: Apache-2.0
// The graph service's durable state (--state FILE). A checkpoint is taken after every session
// event that leaves no day open, so it holds all the service knows between days. Checkpoints are
// kept from the newest one whose samples the buffer has all committed and whose states the
// predictor has all answered: restarting there regenerates every sample and state either may
// lack (with the same keys and seqs, so each recognises what it has) and needs nothing from
// ingest before its next_seq.
#pragma once

#include <cstdint>
#include <deque>
#include <filesystem>
#include <map>
#include <string>

#include "streak/core/result.hpp"
#include "streak/scene/types.hpp"

namespace streak::services {

// Per household: what the samples of its latest session added up to (logged at SESSION_END).
struct HouseholdCounts {
  std::int32_t session = -1;
  std::uint32_t n_train_days = 0;
  std::uint32_t n_test_days = 0;
  std::uint64_t n_train_samples = 0;
  std::uint64_t n_test_samples = 0;
  std::uint64_t n_ticks = 0;
};

// What the consumers have of the graph's streams: every seq below these is done (the buffer
// committed the sample, the predictor answered the state).
struct ConsumerMarks {
  std::uint64_t samples_next_seq = 1;
  std::uint64_t states_next_seq = 1;
};

struct GraphCheckpoint {
  std::uint64_t next_seq = 1;    // ingest's stream: the first seq not processed yet
  std::uint64_t sample_seq = 0;  // the sample stream: the last seq used
  std::uint64_t state_seq = 0;   // the state stream: the last seq used
  std::string household;         // the open session's ("" before the first)
  std::int32_t session = -1;
  scene::ParentVector home;  // the household's home locations (empty before its first train day)
  scene::Split split = scene::Split::kTrain;
  std::int32_t day = 0;
  int n_sessions_ended = 0;
  std::map<std::string, HouseholdCounts> counts;
};

class CheckpointLog {
 public:
  // The log in `path` (empty: kept in memory only), or a fresh one if the file does not exist.
  static Result<CheckpointLog> load(const std::filesystem::path& path);

  // Where a restart continues: the oldest checkpoint kept.
  const GraphCheckpoint& restart_point() const { return kept_.front(); }
  std::size_t size() const { return kept_.size(); }

  // Adds the newest checkpoint, drops the ones before the newest that `done` covers, and saves
  // the file.
  Status append(GraphCheckpoint checkpoint, const ConsumerMarks& done);
  // The drop step alone (the consumers did more); saves only if something was dropped.
  Result<bool> prune(const ConsumerMarks& done);

 private:
  explicit CheckpointLog(std::filesystem::path path) : path_(std::move(path)) {}
  bool drop_done(const ConsumerMarks& done);
  Status save() const;

  std::filesystem::path path_;
  std::deque<GraphCheckpoint> kept_{GraphCheckpoint{}};  // oldest first, never empty
};

}  // namespace streak::services
