// SPDX-License-Identifier: Apache-2.0
// BufferService: the pipeline's system of record for the datasets. Stores every sample from
// streak-graph in SQLite (BufferStore; a redelivered sample is recognised), and when session k's
// training data is complete publishes its training set (D_k, plus the memory M_{k-1} for STREAK or
// D_0..D_{k-1} for joint) on streak/buffer/training_set. When the trainer's features of that set
// arrive it rebuilds the memory to M_k with the learning core's BufferCurator on the store, in one
// transaction. Everything it owns is in the database, so a restart resumes where it stopped.
// It publishes on streak/buffer/position how far the graph's sample stream is committed (every
// seq below next_seq, stored in the same transaction as the items), which bounds how far the
// graph service may run ahead and where a restarted graph service regenerates from.
#pragma once

#include <atomic>
#include <memory>
#include <set>
#include <string>
#include <variant>

#include "streak/dds/endpoints.hpp"
#include "streak/learn/buffer_quota.hpp"
#include "streak/learn/seed.hpp"
#include "streak/learn/strategy.hpp"
#include "streak/store/buffer_store.hpp"

namespace streak::services {

struct BufferServiceConfig {
  std::string data_dir;                      // dataset: the vocabulary size N
  std::string db_path = "streak-buffer.db";  // SQLite file (created if missing)
  bool initialise_empty_db = false;          // --create: an empty file becomes a new database
  // The trainer's strategy (what its training sets hold), and for STREAK the memory's quota rule,
  // beta and selection, with the trainer's seed (random selection).
  learn::Strategy strategy = learn::Strategy::kStreak;
  learn::BufferConfig buffer;
  std::uint64_t seed = learn::kDefaultSeed;
  std::uint32_t chunk_size = 64;  // samples per TrainingSet message
};

class BufferService {
 public:
  static Result<std::unique_ptr<BufferService>> create(dds::ServiceContext& ctx,
                                                       const BufferServiceConfig& config);
  // A listener waiting for room in the inbox is released before the readers go.
  ~BufferService() { inbox_.close(); }
  Status run(const std::atomic<bool>& stop);

  store::BufferStore& store() { return *store_; }
  std::uint64_t n_rejected() const { return status_->n_rejected(); }

 private:
  using Item = std::variant<msg::TrainingSample, msg::SessionEvent, msg::SampleFeatures>;
  BufferService(dds::ServiceContext& ctx, const BufferServiceConfig& config);
  Status store_batch(std::vector<Item>& batch);
  Status store_item(const Item& item);
  // The sample stream's seq of an item (samples and their session events; 0 for features).
  static std::uint64_t stream_seq(const Item& item);
  // Takes a stored item's seq into the committed prefix; true if the prefix grew.
  bool take_seq(std::uint64_t seq);
  // kValidation if the store holds `session` under another household (a forged or stray message).
  Status check_household(std::int32_t session, const std::string& household);
  // Moves sessions forward: complete -> training set published -> memory curated.
  Status advance();
  Status publish_training_set(const store::SessionRecord& session);
  Status curate(std::int32_t session);

  dds::Endpoints endpoints_;
  BufferServiceConfig config_;
  std::int32_t n_nodes_ = 0;
  std::unique_ptr<store::BufferStore> store_;
  std::unique_ptr<dds::Writer<msg::TrainingSetPubSubType>> training_sets_;
  std::unique_ptr<dds::PositionPublisher> position_;
  std::unique_ptr<dds::StatusReporter> status_;
  dds::Inbox<Item> inbox_;
  std::uint64_t stream_next_seq_ = 1;        // every sample-stream seq below it is committed
  std::set<std::uint64_t> committed_ahead_;  // committed seqs above a gap (arrived early)
  std::uint64_t n_duplicates_ = 0;
  std::uint64_t n_stored_ = 0;
  // Last, so they are destroyed first: their callbacks use the members above.
  std::unique_ptr<dds::Reader<msg::TrainingSamplePubSubType>> samples_;
  std::unique_ptr<dds::Reader<msg::SessionEventPubSubType>> events_;
  std::unique_ptr<dds::Reader<msg::SampleFeaturesPubSubType>> features_;
};

}  // namespace streak::services
