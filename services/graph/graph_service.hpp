// SPDX-License-Identifier: Apache-2.0
// GraphService: keeps each household's graph state from the validated observations and publishes,
// for every dt grid tick, the graph state (the day's last one marked day_end) and its delta, and
// every sample (G_t-dt, G_t, t) with day and session boundaries (streak/samples/session). The
// samples come from the same DayAssembler as the batch loader, so they equal the library's samples
// exactly. Crash safety: after every session event that leaves no day open the service checkpoints
// (graph_checkpoint.hpp) and publishes on streak/graph/position where a restart would continue;
// ingest resends from there. The sample stream stays within sample_window seqs of what the
// buffer committed (streak/buffer/position) and the state stream within state_window seqs of
// what the predictor answered (streak/predict/position), so their durable histories always hold
// what either may still need, and a restart regenerates what they might lack.
#pragma once

#include <atomic>
#include <chrono>
#include <map>
#include <memory>
#include <string>

#include "graph_checkpoint.hpp"
#include "sequencer.hpp"
#include "streak/dds/await_readers.hpp"
#include "streak/dds/endpoints.hpp"
#include "streak/scene/dataset.hpp"
#include "streak/scene/day_assembler.hpp"

namespace streak::services {

struct GraphConfig {
  std::string data_dir;  // dataset: vocabulary and household nodes
  scene::DatasetForm form = scene::DatasetForm::kAuto;
  double dt_min = scene::kDefaultDtMin;  // grid step
  int exit_after_sessions = 0;           // > 0: return after this many SESSION_ENDs
  std::string state_path;                // checkpoint log (empty: none; a restart starts over)
  // Publish no sample more than this many seqs ahead of the buffer's committed position (0: no
  // limit, for runs without a buffer). Below the durable history's depth, so a restarted buffer
  // gets every sample it had not committed.
  std::uint64_t sample_window = 4096;
  // The same for graph states and the predictor's answered position (0: no predictor runs).
  std::uint64_t state_window = 4096;
  // Take no observation before this many readers of streak/graph/state matched (the predictor,
  // a watcher): the state stream is volatile, so a tick published before they match is lost to
  // them.
  dds::ReaderWait state_readers;
};

class GraphService {
 public:
  static Result<std::unique_ptr<GraphService>> create(dds::ServiceContext& ctx,
                                                      const GraphConfig& config);
  // A listener waiting for room in the inbox is released before the readers go.
  ~GraphService() { inbox_.close(); }

  // Processes the stream until stop (or until exit_after_sessions sessions ended).
  Status run(const std::atomic<bool>& stop);

  const std::map<std::string, HouseholdCounts>& counts() const { return counts_; }
  std::uint64_t n_rejected() const { return status_->n_rejected(); }
  // Observation writers (streak-ingest) matched right now.
  int n_observation_writers() const { return observations_->matched(); }

 private:
  GraphService(dds::ServiceContext& ctx, const GraphConfig& config, CheckpointLog checkpoints);
  Status handle(const StreamItem& item);
  Status on_event(const msg::SessionEvent& event);
  Status on_observation(const msg::Observation& observation);
  // ends_day: the steps finish() returned; their last tick is marked day_end.
  Status publish(scene::AssembledSteps&& steps, bool ends_day = false);
  Status publish_sample_event(msg::SessionEventKind kind);
  // Before seq `seq` of a stream goes out: waits while it lies `window` beyond the consumer's
  // position `done` (`who` names the consumer in the status).
  void await_consumer(std::uint64_t seq, std::uint64_t window,
                      const std::atomic<std::uint64_t>& done, const char* who);
  GraphCheckpoint checkpoint() const;
  void restore(const GraphCheckpoint& checkpoint);
  // After an item: checkpoint if no day is open.
  Status persist();
  // The buffer committed more: drop the checkpoints it made unnecessary.
  Status prune_checkpoints();
  // Where a restart would continue, for ingest.
  Status publish_position();
  // At the end: the consumers finish, so the position reaches the end of the stream.
  void await_consumers(const std::atomic<bool>& stop);
  // No item popped for a while though later ones wait: say which seq is missing.
  void report_gap();
  ConsumerMarks consumer_marks() const;

  dds::Endpoints endpoints_;
  GraphConfig config_;
  std::unique_ptr<scene::DatasetSource> source_;
  std::unique_ptr<dds::Writer<msg::GraphStatePubSubType>> states_;
  std::unique_ptr<dds::Writer<msg::GraphDeltaPubSubType>> deltas_;
  std::unique_ptr<dds::Writer<msg::TrainingSamplePubSubType>> samples_;
  std::unique_ptr<dds::Writer<msg::SessionEventPubSubType>> sample_events_;
  std::unique_ptr<dds::PositionPublisher> position_;
  std::unique_ptr<dds::StatusReporter> status_;
  dds::Inbox<StreamItem> inbox_;
  Sequencer sequencer_;
  CheckpointLog checkpoints_;
  std::atomic<std::uint64_t> buffer_next_seq_{1};   // from streak/buffer/position
  std::atomic<std::uint64_t> predict_next_seq_{1};  // from streak/predict/position
  std::uint64_t state_seq_ = 0;                     // last seq on the state stream
  const std::atomic<bool>* stop_ = nullptr;         // run()'s
  std::chrono::steady_clock::time_point last_progress_;
  bool gap_reported_ = false;

  std::map<std::string, HouseholdCounts> counts_;
  int n_sessions_ended_ = 0;
  // The open session and day.
  std::string household_;
  std::int32_t session_ = -1;
  scene::HouseholdNodes nodes_;
  scene::ParentVector home_;  // empty until the first train day's first rows
  std::unique_ptr<scene::DayAssembler> day_;
  scene::Split split_ = scene::Split::kTrain;
  std::int32_t day_index_ = 0;
  std::uint32_t tick_ = 0;
  scene::ParentVector previous_tick_;
  std::uint32_t day_samples_ = 0;
  std::uint64_t seq_ = 0;  // last seq on the sample stream
  // Last, so they are destroyed first: their callbacks use the members above.
  std::unique_ptr<dds::Reader<msg::ObservationPubSubType>> observations_;
  std::unique_ptr<dds::Reader<msg::SessionEventPubSubType>> events_;
  std::unique_ptr<dds::Reader<msg::StreamPositionPubSubType>> buffer_position_;
  std::unique_ptr<dds::Reader<msg::StreamPositionPubSubType>> predict_position_;
};

}  // namespace streak::services
