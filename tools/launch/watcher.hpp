// SPDX-License-Identifier: Apache-2.0
// Watcher: what the launcher shows while the pipeline runs, read over DDS like any subscriber:
// finished session streams, training progress, new model versions, rejects, and a few of the
// relocation predictions the robot would act on after each new model, and the online score of
// every day (ScoreReport). Counts are of distinct
// items: a restarted service regenerates some (same keys), and they are not counted twice.
#pragma once

#include <atomic>
#include <chrono>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <tuple>

#include "score_report.hpp"
#include "streak/dds/reader.hpp"
#include "streak/scene/vocabulary.hpp"

namespace streak::launch {

class Watcher {
 public:
  // vocabulary names the objects in printed predictions; it must outlive the watcher.
  Watcher(const scene::Vocabulary& vocabulary, int predictions_per_model)
      : vocabulary_(vocabulary), predictions_per_model_(predictions_per_model) {}
  Status open(dds::ServiceContext& ctx);

  int n_sessions_streamed() const { return n_sessions_streamed_; }
  std::uint32_t newest_model() const { return newest_model_; }
  std::uint64_t n_predictions() const { return n_predictions_; }
  std::uint64_t n_states() const { return n_states_; }
  std::uint64_t n_rejects() const { return n_rejects_; }
  // Test-day ticks answered, and how many of them by a model other than their session's
  // (version session + 1): what --await-model rules out.
  std::uint64_t n_test_predictions() const { return n_test_predictions_; }
  std::uint64_t n_test_by_another_model() const { return n_test_by_another_model_; }
  // Since when nothing new happened (a sample-stream event, a state, an epoch, a model, a
  // prediction), and what each service last said it was doing: what a stall waits on.
  std::chrono::steady_clock::duration idle_for() const;
  std::string service_report() const;
  // The days scored so far (streak/predict/scores).
  const ScoreReport& scores() const { return scores_; }

 private:
  void on_sample_event(const msg::SessionEvent& event);
  void on_progress(const msg::TrainingProgress& progress);
  void on_snapshot(const msg::ModelSnapshot& snapshot);
  void on_prediction(const msg::RelocationPrediction& prediction);
  void on_state(const msg::GraphState& state);
  void on_status(const msg::ServiceStatus& status);
  void progressed();
  std::string node_name(std::int32_t index) const;

  const scene::Vocabulary& vocabulary_;
  const int predictions_per_model_;
  std::atomic<int> n_sessions_streamed_{0};
  std::atomic<std::uint32_t> newest_model_{0};
  std::atomic<std::uint64_t> n_predictions_{0};
  std::atomic<std::uint64_t> n_states_{0};
  std::atomic<std::uint64_t> n_rejects_{0};
  std::atomic<std::uint64_t> n_test_predictions_{0};
  std::atomic<std::uint64_t> n_test_by_another_model_{0};
  mutable std::mutex seen_mutex_;
  std::set<std::int32_t> sessions_ended_;
  std::map<std::string, std::uint64_t> newest_state_seq_;  // per household
  std::set<std::tuple<std::string, int, std::int32_t, std::uint32_t>> answered_ticks_;
  std::map<std::string, std::string> service_detail_;  // service -> its last status
  std::map<std::string, std::string> service_peers_;   // service -> peers it cannot authenticate
  std::map<std::string, std::int32_t> session_of_;     // household -> its learning session
  std::atomic<std::int64_t> last_progress_ns_{
      std::chrono::steady_clock::now().time_since_epoch().count()};
  ScoreReport scores_;
  std::mutex print_mutex_;
  std::uint32_t printed_for_model_ = 0;
  int n_printed_ = 0;
  // Last, so they are destroyed first: their callbacks use the members above.
  std::unique_ptr<dds::Reader<msg::SessionEventPubSubType>> events_;
  std::unique_ptr<dds::Reader<msg::TrainingProgressPubSubType>> progress_;
  std::unique_ptr<dds::Reader<msg::ModelSnapshotPubSubType>> snapshots_;
  std::unique_ptr<dds::Reader<msg::RelocationPredictionPubSubType>> predictions_;
  std::unique_ptr<dds::Reader<msg::RejectPubSubType>> rejects_;
  std::unique_ptr<dds::Reader<msg::GraphStatePubSubType>> states_;
  std::unique_ptr<dds::Reader<msg::ServiceStatusPubSubType>> status_;
  std::unique_ptr<dds::Reader<msg::DayScorePubSubType>> day_scores_;
};

}  // namespace streak::launch
