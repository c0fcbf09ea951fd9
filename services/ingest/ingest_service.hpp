// SPDX-License-Identifier: Apache-2.0
// IngestService: the pipeline's entrance. Streams a dataset directory (either form), or in live
// mode turns a robot's observations (streak/observations/raw, stamped by its clock, labelled
// with nothing but the household) and its clock (streak/clock) into days and learning sessions
// (scene::LiveDays: days cut at a local hour, sessions of N days or per household, every day
// learned from after it was predicted). Every row is validated with the scene layer's
// DayAssembler; the valid ones go out on streak/observations with session, day and time-advance
// events on streak/session. A bad row is skipped, counted, logged and published on
// streak/rejects; the rest goes through.
// Crash safety: ingest streams from where streak-graph stands (streak/graph/position, persisted
// by the graph service): at its own start (a restart resumes there), and again whenever the graph
// service restarted (its run id changed). The input is streamed again from the start with every
// item below that seq left out, so seqs stay those of the first pass: the dataset, or in live mode
// the robot's input as logged (RobotInputLog, --state). Dataset mode ends once the graph service
// persisted the whole stream.
#pragma once

#include <atomic>
#include <chrono>
#include <deque>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "robot_input_log.hpp"
#include "streak/dds/await_readers.hpp"
#include "streak/dds/endpoints.hpp"
#include "streak/scene/dataset.hpp"
#include "streak/scene/day_assembler.hpp"
#include "streak/scene/live_days.hpp"

namespace streak::services {

struct IngestConfig {
  std::string data_dir;  // dataset (both modes: vocabulary, nodes)
  scene::DatasetForm form = scene::DatasetForm::kAuto;
  bool live = false;                // take a robot's observations instead (live mode)
  scene::LiveOptions live_options;  // live: day cut, reorder bound, days per session
  // Live: the robot's input log (empty: in memory, so a restarted ingest starts from nothing).
  std::string state_path;
  std::vector<std::string> households;  // empty: all, in order (session k = k-th)
  bool include_test = true;             // also stream the test days
  double realtime_factor = 0.0;         // 0: full speed; F: F x real time
  dds::ReaderWait readers{1, 30.0};     // readers of observations to wait for (streak-graph)
  // Before a household's test days, wait for the model trained on it (version session + 1), so
  // the predictions on those days come from a model that has seen the household. Live mode: the
  // stream holds at each session's end until that session's model is out (the robot's input is
  // still logged meanwhile), so every day is predicted by the model of the sessions before it,
  // whatever the machine's speed (a reproducible run; a robot would rather not wait). A snapshot
  // counts only if its version is its session + 1 and, in dataset mode, that session is one of
  // the stream's households (a forged far-future version is rejected, not taken as out).
  bool await_model = false;
  double await_timeout_s = 3600.0;
};

class IngestService {
 public:
  static Result<std::unique_ptr<IngestService>> create(dds::ServiceContext& ctx,
                                                       const IngestConfig& config);
  // A listener waiting for room in the inbox is released before the readers go.
  ~IngestService();

  // Dataset mode: streams everything and returns (or returns early on stop). Live mode: turns the
  // robot's input into the stream until stop; what is open then (a day, a session) stays open
  // for the restart.
  Status run(const std::atomic<bool>& stop);

  std::uint64_t n_published() const { return status_->n_published(); }
  std::uint64_t n_received() const { return status_->n_received(); }
  std::uint64_t n_rejected() const { return status_->n_rejected(); }
  // Live mode: writers of raw observations (the robot) matched right now.
  int n_raw_writers() const { return raw_ ? raw_->matched() : 0; }

 private:
  IngestService(dds::ServiceContext& ctx, const IngestConfig& config);
  Status run_dataset(const std::atomic<bool>& stop);
  Status run_live(const std::atomic<bool>& stop);
  class LivePublisher;
  // Live mode: the input log and the readers of the robot's topics.
  Status open_live();
  using RobotInput = std::variant<msg::RobotObservation, msg::RobotClock>;
  // Live mode: one input from the robot, logged and then fed to live_days_; a clock tick waits
  // in held_clocks_ until the observations before it are in.
  Status take(const RobotInput& input);
  // A robot time more than max_time_step_s past the newest (a clock jump, or a forged
  // far-future stamp) is held, not logged, until kJumpConfirmations inputs in a row confirm it;
  // input back within the bound refuses what was held. True when `input` was held or refused.
  Result<bool> held_as_jump(const RobotInput& input, double stamp_s);
  void refuse_held_jump(const std::string& why);
  Status apply_clock(double stamp_s);
  // Applies the held ticks whose observations are in, or that waited kClockHold for them.
  Status release_clocks();
  Status wait_for_readers(const std::atomic<bool>& stop);

  // Where streak-graph stands; the stream follows one graph run at a time.
  struct GraphPosition {
    std::uint64_t run_id = 0;
    std::uint64_t next_seq = 1;
    std::int32_t session = -1;
    std::string household;
  };
  std::optional<GraphPosition> graph_position() const;
  Result<GraphPosition> await_graph_position(const std::atomic<bool>& stop);
  // The graph service restarted since the stream began following it.
  bool graph_restarted() const;
  // Live mode: (re)starts following the graph and replays the logged input up to now.
  Status follow_live(const GraphPosition& position);
  // Dataset mode: (re)starts the stream's state and leaves out everything below position.next_seq.
  void follow(const GraphPosition& position);
  Status stream_dataset(const std::atomic<bool>& stop);
  // Dataset mode: returns once the graph service persisted every seq sent (or restarted).
  Status await_graph_persisted(const std::atomic<bool>& stop);
  // Items below skip_below_ were processed by the graph already: counted, not sent.
  bool sends_next() const { return seq_ + 1 >= skip_below_; }

  // One household's stream: session events around its days.
  Status begin_session(const std::string& household, std::uint32_t n_train, std::uint32_t n_test);
  Status end_session();
  // TRAIN_END: the household's training days are out (once per session).
  Status end_training();
  Status wait_for_model(std::uint32_t version, const std::atomic<bool>& stop);
  Status begin_day(scene::Split split, std::int32_t day, double first_time_min);
  // Validates and publishes one row; a bad row is rejected (source names its place).
  Status offer(const scene::Observation& row, const std::string& source);
  // Publishes one valid row of the open day.
  Status publish_row(const scene::Observation& row);
  // Live mode: the open day has every row before time_min.
  Status advance_day(double time_min);
  Status end_day(double last_time_min);
  void pace(double time_min, const std::atomic<bool>& stop);
  Status publish_event(msg::SessionEvent& event);
  // A model snapshot (listener thread): taken as out if it is a session of the stream's
  // n_sessions by the version rule, else rejected.
  void on_snapshot(const msg::ModelSnapshot& snapshot, std::int64_t n_sessions);

  dds::Endpoints endpoints_;
  IngestConfig config_;
  std::unique_ptr<scene::DatasetSource> source_;
  std::unique_ptr<dds::Writer<msg::ObservationPubSubType>> observations_;
  std::unique_ptr<dds::Writer<msg::SessionEventPubSubType>> events_;
  std::unique_ptr<dds::StatusReporter> status_;
  dds::Inbox<RobotInput> raw_inbox_;
  std::atomic<std::uint32_t> newest_model_{0};
  bool train_ended_ = false;
  mutable std::mutex position_mutex_;
  std::optional<GraphPosition> graph_position_;  // newest from streak/graph/position
  std::uint64_t followed_run_ = 0;               // the graph run the stream follows
  std::uint64_t skip_below_ = 1;
  std::uint64_t seq_base_ = 0;   // live mode without a log: the graph's stream continues here
  std::uint64_t n_skipped_ = 0;  // items the graph had already (resumed streams)
  // Live mode: the robot's input so far, and the stream it makes.
  std::unique_ptr<RobotInputLog> input_log_;
  std::unique_ptr<LivePublisher> live_publisher_;
  std::unique_ptr<scene::LiveDays> live_days_;
  std::uint64_t newest_robot_seq_ = 0;  // RobotObservation.seq, newest received (or given up on)
  double newest_clock_s_ = -std::numeric_limits<double>::infinity();  // robot time applied
  // Newest robot time taken in (a clock applied or held for its observations, a report logged),
  // and a leap held unconfirmed.
  double newest_robot_time_s_ = -std::numeric_limits<double>::infinity();
  static constexpr std::size_t kJumpConfirmations = 3;
  std::vector<std::pair<RobotInput, double>> jump_held_;
  std::uint64_t n_redelivered_ = 0;  // robot input logged before, met again in the history
  struct HeldClock {
    msg::RobotClock tick;
    std::chrono::steady_clock::time_point since;
  };
  std::deque<HeldClock> held_clocks_;
  static constexpr std::size_t kMaxHeldClocks = 10000;  // the clock topic's history

  // The open session and day.
  std::string household_;
  scene::HouseholdNodes nodes_;
  std::int32_t session_ = -1;
  std::uint32_t n_train_days_ = 0;
  std::uint32_t n_test_days_ = 0;
  scene::Split split_ = scene::Split::kTrain;
  std::int32_t day_ = 0;
  std::unique_ptr<scene::DayAssembler> validator_;
  double last_row_time_ = 0.0;
  std::uint64_t day_first_seq_ = 0;
  std::uint32_t day_rows_ = 0;
  std::uint64_t seq_ = 0;  // last seq used (observations and events share it)
  // Last, so they are destroyed first: their callbacks use the members above.
  std::unique_ptr<dds::Reader<msg::RobotObservationPubSubType>> raw_;
  std::unique_ptr<dds::Reader<msg::RobotClockPubSubType>> clock_;
  std::unique_ptr<dds::Reader<msg::ModelSnapshotPubSubType>> snapshots_;
  std::unique_ptr<dds::Reader<msg::StreamPositionPubSubType>> graph_positions_;
};

}  // namespace streak::services
