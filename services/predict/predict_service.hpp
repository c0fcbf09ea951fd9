// SPDX-License-Identifier: Apache-2.0
// PredictService: tells the robot which objects are about to be relocated. It keeps the newest
// model snapshot (streak/model/snapshot; the GTM is rebuilt from snapshot.parameters the moment
// one arrives, before the next prediction) and answers
//  - every graph state tick (streak/graph/state) with one RelocationPrediction, request_id 0;
//  - every PredictionRequest (streak/predict/request) with one RelocationPrediction carrying its
//    request_id, rolled out for the request's n_steps (split, day and tick are 0: a request has
//    none).
// Before any model arrived it still answers, with model_version 0 and no relocations, so a
// consumer sees one prediction per tick from the start. The relocations come from rollout.hpp.
// Bad input (a parent vector of the wrong length or with an index outside [-1, N), an evaluated
// node without a parent, n_steps outside 1..12, request_id 0, a snapshot whose n_nodes, hidden
// width or parameter count does not fit the vocabulary, version 0 or not newer than the version
// in use, non-finite parameters or any beyond +-1e3) is rejected with a logged reason on
// streak/rejects and counted; the service keeps running and a rejected snapshot leaves the
// previous model in place. A snapshot of a session past the one the states reached (and past the
// version after the one in use) waits until they reach it: a forged far-future version never
// blocks the genuine ones. With DDS Security only the train identity may publish snapshots.
// Crash safety: the seq of the last state answered (the graph's state stream) is persisted
// (--state FILE) after each answer and published on streak/predict/position, so the graph
// service keeps what the predictor has not answered: its durable state history holds the recent
// ticks for a predictor that comes back, and a restarted graph service regenerates them. A state
// already answered (redelivered or regenerated) is not answered again, and a gap in the seqs is
// counted and reported.
// Online scoring: every state-tick prediction (not a request) is scored against the ticks that
// follow it in its day, as the offline evaluation scores a test day (eval::PrequentialScorer,
// L = n_steps); when a day closes (its day_end tick, or a tick of another day) the service logs
// and publishes one DayScore per model version that answered it (streak/predict/scores) and, with
// --scores FILE, stores it (store::ScoreStore). The open day's pending predictions and counts go
// into that file after every tick, with the state seq scored, so a restart continues the day
// without losing or doubling a count.
#pragma once

#include <atomic>
#include <chrono>
#include <deque>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <variant>

#include "model_gate.hpp"
#include "online_scoring.hpp"
#include "rollout.hpp"
#include "streak/dds/await_readers.hpp"
#include "streak/dds/endpoints.hpp"
#include "streak/eval/prequential_scorer.hpp"
#include "streak/model/gtm.hpp"
#include "streak/scene/vocabulary.hpp"
#include "streak/store/score_store.hpp"

namespace streak::services {

struct PredictConfig {
  std::string data_dir;  // dataset directory: the vocabulary (node ids, names, dynamic mask)
  std::int32_t n_steps = scene::kMaxLookahead;  // rollout steps of dt for tick predictions, 1..L
  double dt_min = scene::kDefaultDtMin;         // grid step in minutes
  eval::DecisionRule rule;  // which parent a rollout step predicts (the paper's argmax rule)
  // Take no state before this many readers of streak/predict/relocations matched (the robot, a
  // watcher): predictions are volatile, one written before they match is lost to them.
  dds::ReaderWait prediction_readers;
  // Answer each session's test-day states with that session's model, version session + 1, and
  // its training-day states with the model of the sessions before it, version session: hold a
  // state (and every state after it, to keep the order) until that model is in use, and adopt a
  // newer snapshot only when the states reach its session. Ingest's --await-model waits for the
  // model too, but on another host the snapshot can reach predict after the test-day states,
  // and the next one before them. In live mode (no test days) this keeps a lagging predictor
  // from answering the last ticks of a session with the model trained on them. Requests get the
  // model in use.
  bool await_model = false;
  // How long a held state may wait for its model before the service fails (is the trainer up?),
  // as ingest's wait for the model: never answered by another model, never held forever.
  double await_timeout_s = 3600.0;
  std::string state_path;  // the last state seq answered (empty: not persisted)
  // SQLite file of the online scores and the open day's pending predictions (empty: scores are
  // published only, and a restart begins the open day's scoring anew).
  std::string scores_path;
};

// What the service did, for the exit summary and tests.
struct PredictCounts {
  std::uint64_t n_states = 0;       // graph states answered
  std::uint64_t n_requests = 0;     // requests answered
  std::uint64_t n_relocations = 0;  // relocations over all published predictions
  std::uint64_t n_models = 0;       // snapshots adopted
  std::uint64_t n_held = 0;         // states waiting for their session's model now (await_model)
  std::uint64_t n_repeated = 0;     // states answered before (redelivered or regenerated)
  std::uint64_t n_missed = 0;       // state ticks that never arrived (gaps in a household's seq)
  std::uint64_t n_day_scores = 0;   // DayScores published
};

class PredictService {
 public:
  static Result<std::unique_ptr<PredictService>> create(dds::ServiceContext& ctx,
                                                        const PredictConfig& config);
  // A listener waiting for room in the inbox is released before the readers go.
  ~PredictService() { inbox_.close(); }

  // Answers states and requests until stop, then logs the counts.
  Status run(const std::atomic<bool>& stop);

  // Thread-safe observers (tests, the all-in-one binary).
  std::uint32_t model_version() const { return model_version_; }  // 0 until a model arrived
  std::uint64_t n_predictions() const { return n_predictions_; }
  std::uint64_t n_rejected() const { return status_->n_rejected(); }
  PredictCounts counts() const;
  // Matched peers right now: graph-state writers (streak-graph) and prediction readers.
  int n_state_writers() const { return states_->matched(); }
  int n_prediction_readers() const { return predictions_->matched(); }

 private:
  // A new snapshot goes into pending_models_; the wake-up item makes run() look at it.
  struct ModelArrived {};
  using Item = std::variant<msg::GraphState, msg::PredictionRequest, ModelArrived>;

  PredictService(dds::ServiceContext& ctx, const PredictConfig& config,
                 scene::Vocabulary vocabulary);
  void on_snapshot(msg::ModelSnapshot&& snapshot);
  // Adopts the newest waiting snapshot of a version up to max_version, if valid (else rejected
  // and reported); the older waiting ones are dropped.
  void adopt_pending_model(std::uint32_t max_version);
  static bool is_test_day(const msg::GraphState& state);
  // With await_model, the newest model that may answer a state of session k: v(k+1), trained
  // on it, for its test days; v(k), trained before it, for its training days.
  static std::uint32_t newest_model_for(const msg::GraphState& state);
  // A state before the model newest_model_for(state) is in use.
  bool needs_newer_model(const msg::GraphState& state) const;
  void hold(msg::GraphState&& state);
  // False for a state answered (or taken) before; counts and reports a gap before it.
  bool admit(const msg::GraphState& state);
  // After a state was answered (or rejected): the mark, persisted and published.
  Status mark_answered(const msg::GraphState& state);
  Status load_state();
  // With await_model every state passes here: answers the held states, in order, each after
  // adopting the newest model it may use, up to the first that still needs a newer model; an
  // error once that one waited longer than await_timeout_s.
  Status release_held_states();
  Status on_state(const msg::GraphState& state);
  Status on_request(const msg::PredictionRequest& request);
  // Rolls out `state` (validated) and publishes the prediction filled in so far; returns its
  // moves.
  Result<std::vector<PredictedMove>> predict(const scene::ParentVector& state, std::int32_t n_steps,
                                             msg::RelocationPrediction& prediction);
  // Scores the prediction made on `state` (unless scored before a restart); publishes, logs and
  // stores the scores of a day it closes, and stores the open day.
  Status score(const msg::GraphState& state, scene::ParentVector parent,
               std::vector<PredictedMove> moves, std::uint32_t model_version);
  // Empty if the parent vector is usable; else the reason.
  std::optional<std::string> check_state(const std::vector<std::int16_t>& parent,
                                         scene::ParentVector& out) const;
  void log_prediction(const msg::RelocationPrediction& prediction) const;

  dds::Endpoints endpoints_;
  PredictConfig config_;
  scene::Vocabulary vocabulary_;
  model::DynamicMask mask_;
  ModelGate gate_;
  std::unique_ptr<dds::Writer<msg::RelocationPredictionPubSubType>> predictions_;
  std::unique_ptr<dds::PositionPublisher> position_;
  std::unique_ptr<dds::Writer<msg::DayScorePubSubType>> day_scores_;
  std::unique_ptr<dds::StatusReporter> status_;
  dds::Inbox<Item> inbox_;

  std::unique_ptr<model::Gtm<float>> model_;  // service thread only
  std::deque<msg::GraphState> held_;          // service thread only (await_model)
  // Since when held_.front() waits for its model.
  std::optional<std::chrono::steady_clock::time_point> front_blocked_since_;
  std::uint64_t answered_seq_ = 0;          // last state seq answered
  std::uint64_t admitted_seq_ = 0;          // last state seq taken in (answered or held)
  std::int64_t newest_state_session_ = -1;  // of the states taken in (-1: none yet)
  OnlineScoring scoring_;                   // service thread only
  std::atomic<std::uint32_t> model_version_{0};
  std::atomic<std::uint64_t> n_predictions_{0};
  mutable std::mutex counts_mutex_;
  PredictCounts counts_;
  // Last, so they are destroyed first: their callbacks use the members above.
  std::unique_ptr<dds::Reader<msg::ModelSnapshotPubSubType>> snapshots_;
  std::unique_ptr<dds::Reader<msg::GraphStatePubSubType>> states_;
  std::unique_ptr<dds::Reader<msg::PredictionRequestPubSubType>> requests_;
};

}  // namespace streak::services
