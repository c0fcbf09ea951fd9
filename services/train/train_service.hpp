// SPDX-License-Identifier: Apache-2.0
// TrainService: trains one learning session at a time, when the buffer service has sent the
// session's whole training set, with the learning core's Learner (the code streak-experiment's
// StrategyRunner trains with offline, so equal inputs give equal weights). After each session it
// checkpoints (weights, Adam state, Fisher, anchor, session), publishes a versioned model snapshot
// (durable: a late predictor gets the newest), the curation features of the set under the new
// model, and per-epoch progress. Sets that arrive while it trains queue up (bounded: see
// kMaxQueuedSessions; a chunk past a bound is rejected with the reason); a restart resumes after
// the last checkpointed session.
#pragma once

#include <atomic>
#include <filesystem>
#include <map>
#include <memory>

#include "streak/dds/endpoints.hpp"
#include "streak/learn/learner.hpp"
#include "streak/learn/training_set.hpp"

namespace streak::services {

struct TrainServiceConfig {
  std::string data_dir;  // dataset: vocabulary and dynamic mask
  std::filesystem::path checkpoint_dir = "checkpoints";
  learn::TrainingConfig training;          // strategy, epochs, seed, lambda, ...
  std::uint32_t feature_chunk_size = 256;  // features per SampleFeatures message
};

class TrainService {
 public:
  static Result<std::unique_ptr<TrainService>> create(dds::ServiceContext& ctx,
                                                      const TrainServiceConfig& config);
  // A listener waiting for room in the inbox is released before the readers go.
  ~TrainService() { inbox_.close(); }
  Status run(const std::atomic<bool>& stop);

  std::int32_t n_completed_sessions() const { return learner_->n_completed_sessions(); }

 private:
  // A training set being received, chunk by chunk.
  struct PendingSet {
    std::uint32_t n_chunks = 0;
    std::map<std::uint32_t, msg::TrainingSet> chunks;
    bool complete() const { return n_chunks > 0 && chunks.size() == n_chunks; }
  };
  // The set as the learning core wants it: samples owned here, split into D_k and the others.
  struct SessionSet {
    std::vector<scene::Sample> samples;
    std::vector<learn::SampleKey> keys;
    std::vector<float> weights;  // the buffer's, per sample
    learn::TrainingSet split;
    std::string household;
  };

  TrainService(dds::ServiceContext& ctx, const TrainServiceConfig& config);
  Status resume_from_checkpoint();
  void receive(msg::TrainingSet&& chunk);
  // Empties a pending set, out of the samples count.
  void forget(PendingSet& pending);
  // Bounds on what waits (receive): far more than a genuine buffer's sets in flight (a live
  // trainer lagging tens of sessions behind, sets of thousands of samples).
  static constexpr std::int32_t kMaxQueuedSessions = 1024;
  static constexpr std::uint32_t kMaxChunks = 1 << 16;
  static constexpr std::size_t kMaxPendingSamples = std::size_t{1} << 22;
  Result<SessionSet> assemble(std::int32_t session, const PendingSet& pending) const;
  Status train(std::int32_t session, const SessionSet& set);
  Status publish_features(std::int32_t session, const SessionSet& set);
  // A redelivered set of the last trained session: its features again (the buffer may lack them).
  Status resend_features();
  Status publish_snapshot(double train_seconds);

  dds::Endpoints endpoints_;
  TrainServiceConfig config_;
  std::unique_ptr<learn::Learner> learner_;
  std::unique_ptr<dds::Writer<msg::ModelSnapshotPubSubType>> snapshots_;
  std::unique_ptr<dds::Writer<msg::SampleFeaturesPubSubType>> features_;
  std::unique_ptr<dds::Writer<msg::TrainingProgressPubSubType>> progress_;
  std::unique_ptr<dds::StatusReporter> status_;
  dds::Inbox<msg::TrainingSet> inbox_;
  std::map<std::int32_t, PendingSet> pending_;
  std::size_t n_pending_samples_ = 0;  // in pending_
  std::int32_t n_nodes_ = 0;
  // Last, so they are destroyed first: their callbacks use the members above.
  std::unique_ptr<dds::Reader<msg::TrainingSetPubSubType>> sets_;
};

}  // namespace streak::services
