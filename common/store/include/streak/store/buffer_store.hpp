// SPDX-License-Identifier: Apache-2.0
// BufferStore: the buffer service's system of record in one SQLite file. It keeps every session's
// samples, the curation features the trainer sent, the memory buffer now (as the learning core's
// MemoryStore, so BufferCurator runs on it unchanged) and a log of the memory after every session.
//
// Schema (version 1):
//   sessions(session PK, household, n_train_expected NULL until the graph closed the session,
//            state: 'receiving' | 'complete' | 'set_published' | 'curated')
//   samples(session, split 0 train / 1 test, day, idx, time_min, before BLOB, after BLOB)
//            PK (session, split, day, idx): a redelivered sample is recognised and ignored
//   features(model_session, session, day, idx, feature BLOB float32 x 54)   PK all but feature
//   memory(session, day, idx, weight, rank, after_session)   the buffer now; PK (session, day, idx)
//   memory_sessions(session PK, n_source)                      |D_j| of each session held
//   memory_log(after_session, session, n_kept, n_source)       the memory after every rebuild
// Parent vectors are int16 blobs (N entries), features float32 blobs.
//   Memory per session: sqlite3 buffer.db "SELECT * FROM memory_log ORDER BY 1, 2"
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "streak/learn/memory_store.hpp"
#include "streak/store/sqlite.hpp"

namespace streak::store {

enum class SessionState { kReceiving, kComplete, kSetPublished, kCurated };
const char* session_state_name(SessionState state);

struct SessionRecord {
  std::int32_t session = 0;
  std::string household;
  std::optional<std::int64_t> n_train_expected;
  SessionState state = SessionState::kReceiving;
};

struct StoredSample {
  learn::SampleKey key;
  scene::Split split = scene::Split::kTrain;
  scene::Sample sample;
};

struct MemoryLogRow {
  std::int32_t after_session = 0;
  std::int32_t session = 0;
  std::int64_t n_kept = 0;
  std::int64_t n_source = 0;
};

class BufferStore final : public learn::MemoryStore {
 public:
  // Opens the database, or creates it if the file is missing. An existing file must be a sound
  // buffer database, else kStorage and the file is left as it is: not a regular file, failing
  // PRAGMA quick_check, without the schema table (a foreign database) or of another schema
  // version. An empty (0-byte) file is refused too unless initialise_empty_file (--create):
  // a truncated database and a touched new file look the same, and only the user knows which.
  static Result<std::unique_ptr<BufferStore>> open(const std::filesystem::path& path,
                                                   std::int32_t n_nodes,
                                                   bool initialise_empty_file = false);

  Database& database() { return *db_; }

  // Sessions
  Status upsert_session(std::int32_t session, const std::string& household);
  Status set_expected(std::int32_t session, std::int64_t n_train);
  Status set_state(std::int32_t session, SessionState state);
  Result<std::vector<SessionRecord>> sessions() const;
  // The household a session was opened for; nullopt if the session is not stored.
  Result<std::optional<std::string>> household_of(std::int32_t session) const;

  // The graph's sample stream (samples and their session events share one seq): every seq below
  // it is committed. 1 for a new database.
  Result<std::uint64_t> stream_next_seq() const;
  Status set_stream_next_seq(std::uint64_t next_seq);

  // Samples: false if it was already stored (a redelivery).
  Result<bool> insert_sample(const StoredSample& sample);
  Result<std::int64_t> count_samples(std::int32_t session, scene::Split split) const;
  // A session's samples of one split in stream order (day, idx).
  Result<std::vector<StoredSample>> load_samples(std::int32_t session, scene::Split split) const;

  // Features computed under the model of model_session.
  Status insert_feature(std::int32_t model_session, const learn::SampleKey& key,
                        const std::vector<float>& feature);
  Result<std::int64_t> count_features(std::int32_t model_session) const;
  // The features of `keys` (54 x n, column per key); kState if one is missing.
  Result<Eigen::MatrixXf> load_features(std::int32_t model_session,
                                        const std::vector<learn::SampleKey>& keys) const;

  // MemoryStore: the buffer now. replace_session records `rebuild_session` as after_session.
  void set_rebuild_session(std::int32_t after_session) { rebuild_session_ = after_session; }
  Result<std::vector<learn::MemorySession>> list_sessions() const override;
  Result<std::vector<learn::MemorySample>> load_session(std::int32_t session) const override;
  Status replace_session(const learn::MemorySession& info,
                         std::vector<learn::MemorySample> samples) override;
  Status clear() override;

  Result<std::vector<MemoryLogRow>> memory_log() const;

 private:
  BufferStore(std::unique_ptr<Database> db, std::int32_t n_nodes)
      : db_(std::move(db)), n_nodes_(n_nodes) {}
  Result<scene::ParentVector> parents_of(const std::vector<std::byte>& blob) const;

  std::unique_ptr<Database> db_;
  std::int32_t n_nodes_;
  std::int32_t rebuild_session_ = 0;
};

}  // namespace streak::store
