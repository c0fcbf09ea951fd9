// SPDX-License-Identifier: Apache-2.0
// streak-predict in a test process over loopback, each test on its own domain (150-155, 159-163,
// 176, 177, 181, 182, 194, 197), fed synthetic graph states: one prediction per state tick (model
// version 0 and no relocations before any model), the newest snapshot used as soon as it arrived,
// the relocations equal to a rollout written here from algorithm.md with the model library (and to
// a hand-built model whose one move is certain), requests answered with their id and n_steps, and
// bad states, requests and snapshots rejected and counted while the service keeps answering, and
// forged snapshots (an older or equal version, weights beyond the bound) never adopted. A day's
// online score equals the offline evaluation of that day, also across a restart in its middle.
#include <algorithm>
#include <set>

#include <spdlog/spdlog.h>

#include "dds_test_support.hpp"
#include "predict_service.hpp"
#include "streak/dds/wire.hpp"
#include "streak/eval/evaluation.hpp"
#include "streak/learn/gtm_predictor.hpp"
#include "streak/learn/model_mask.hpp"
#include "streak/model/edges.hpp"
#include "streak/scene/dataset.hpp"
#include "streak/store/score_store.hpp"
#include "synthetic_fixture.hpp"

namespace streak {
namespace {

using testing::Collector;
using testing::wait_until;

constexpr double kDt = 10.0;
constexpr auto kWait = std::chrono::seconds(30);

// The rollout of algorithm.md section 5, written out independently of the service: step s gets
// the one-hot state (s = 0) or step s-1's probabilities at time tau + (s+1) dt; a node's move is
// the first step whose argmax differs from its parent in the state with p > threshold.
std::vector<msg::ObjectRelocation> reference_rollout(model::Gtm<float>& gtm,
                                                     const scene::Vocabulary& vocabulary,
                                                     const scene::ParentVector& state, double tau,
                                                     int n_steps, double threshold) {
  std::vector<msg::ObjectRelocation> moves;
  std::vector<bool> moved(state.size(), false);
  Eigen::MatrixXf edges = model::one_hot_edges<float>(state);
  for (int step = 0; step < n_steps; ++step) {
    auto out = gtm.forward(edges, tau + (step + 1) * kDt);
    const scene::ParentVector argmax = model::predicted_parents(out.probabilities);
    for (const std::int32_t i : gtm.mask().evaluated_rows()) {
      const auto node = static_cast<std::size_t>(i);
      const float p = out.probabilities(i, argmax[node]);
      if (moved[node] || argmax[node] == state[node] || !(p > threshold)) continue;
      moved[node] = true;
      msg::ObjectRelocation move;
      move.node(i);
      move.object_id(vocabulary.node(i).id);
      move.from_node(state[node]);
      move.to_node(argmax[node]);
      move.probability(p);
      move.step(static_cast<std::uint32_t>(step));
      move.minutes_ahead(static_cast<float>((step + 1) * kDt));
      moves.push_back(move);
    }
    edges = out.probabilities;
  }
  return moves;
}

class PredictServiceTest : public ::testing::Test {
 protected:
  void SetUp() override {
    auto dataset = testing::write_synthetic(data_.path(), 1, 1, 0);
    ASSERT_TRUE(dataset.ok()) << dataset.error().message;
    vocabulary_ = dataset->vocabulary;
    day_ = dataset->households.front().train.front();
    for (const scene::Sample& sample : day_.samples) {
      states_.push_back(sample.before);
      times_.push_back(sample.time_min - kDt);  // the tick time of the input state
    }
    ASSERT_GE(states_.size(), 20u);
    mask_ = std::make_unique<model::DynamicMask>(learn::model_mask(vocabulary_));
  }

  // Service and probe participants on `domain`, the probe's writers and collectors matched.
  void start(int domain, services::PredictConfig config = {}) {
    service_ctx_ = testing::loopback_context(domain, "test-predict");
    probe_ctx_ = testing::loopback_context(domain, "test-probe");
    ASSERT_TRUE(service_ctx_ && probe_ctx_);
    predictions_ = std::make_unique<Collector<msg::RelocationPredictionPubSubType>>(
        *probe_ctx_, dds::topics::kPredictions);
    rejects_ =
        std::make_unique<Collector<msg::RejectPubSubType>>(*probe_ctx_, dds::topics::kRejects);
    day_scores_ =
        std::make_unique<Collector<msg::DayScorePubSubType>>(*probe_ctx_, dds::topics::kDayScores);
    ensure_snapshot_writer();
    auto states =
        dds::Writer<msg::GraphStatePubSubType>::create(*probe_ctx_, dds::topics::kGraphStates);
    auto requests = dds::Writer<msg::PredictionRequestPubSubType>::create(
        *probe_ctx_, dds::topics::kPredictionRequests);
    ASSERT_TRUE(states.ok() && requests.ok());
    states_writer_ = std::move(*states);
    requests_writer_ = std::move(*requests);

    config.data_dir = data_.path();
    auto sut = services::PredictService::create(*service_ctx_, config);
    ASSERT_TRUE(sut.ok()) << sut.error().message;
    sut_ = std::move(*sut);
    background_ = std::make_unique<testing::Background<services::PredictService>>(*sut_);
    ASSERT_TRUE(states_writer_->wait_for_readers(1, kWait));
    ASSERT_TRUE(requests_writer_->wait_for_readers(1, kWait));
    ASSERT_TRUE(snapshots_->wait_for_readers(1, kWait));
    // Volatile topics, in-process delivery: the service's ends must have matched too.
    ASSERT_TRUE(wait_until(
        [&] {
          return predictions_->matched() > 0 && sut_->n_state_writers() > 0 &&
                 sut_->n_prediction_readers() > 0;
        },
        kWait));
  }

  void TearDown() override {
    if (background_) {
      background_->stop();
      EXPECT_TRUE(background_->ok());
    }
  }

  // The snapshot writer can exist before the service does (a late-joining predictor).
  void ensure_snapshot_writer() {
    if (snapshots_) return;
    if (!probe_ctx_) FAIL() << "no probe context";
    auto snapshots = dds::Writer<msg::ModelSnapshotPubSubType>::create(
        *probe_ctx_, dds::topics::kModelSnapshots);
    ASSERT_TRUE(snapshots.ok());
    snapshots_ = std::move(*snapshots);
  }

  model::Gtm<float> seeded_model(std::uint64_t seed) const { return {*mask_, seed}; }

  // A seeded model whose logits get a bonus of 3 E_ij (influence unit 0 = E_ij, passed to logit
  // unit 0 and on with weight 3), so objects first stay and then move at different steps as the
  // soft edges spread: a rollout that exercises every step, not just step 0.
  model::Gtm<float> sticky_model(std::uint64_t seed) const {
    model::Gtm<float> gtm = seeded_model(seed);
    auto blocks = gtm.blocks();
    blocks.w1.row(0).setZero();
    blocks.w1(0, 2 * vocabulary_.size()) = 1.0F;
    blocks.b1(0) = 0.0F;
    blocks.w2.row(0).setZero();
    blocks.w2(0, 0) = 1.0F;
    blocks.b2(0) = 0.0F;
    blocks.u1.row(0).setZero();
    blocks.u1(0, model::kMsgPair) = 1.0F;
    blocks.u1_bias(0) = 0.0F;
    blocks.u2(0, 0) = 3.0F;
    return gtm;
  }

  void publish_model(std::uint32_t version, const Eigen::VectorXf& params,
                     std::uint32_t n_nodes = 0) {
    publish_snapshot(version, static_cast<std::int32_t>(version) - 1, params, n_nodes);
  }
  // A snapshot of any version and session (a genuine one's version is its session + 1).
  void publish_snapshot(std::uint32_t version, std::int32_t session, const Eigen::VectorXf& params,
                        std::uint32_t n_nodes = 0) {
    msg::ModelSnapshot snapshot;
    snapshot.version(version);
    snapshot.session(session);
    snapshot.strategy("streak");
    snapshot.n_nodes(n_nodes != 0 ? n_nodes : static_cast<std::uint32_t>(vocabulary_.size()));
    snapshot.hidden(model::kHidden);
    snapshot.parameters(std::vector<float>(params.data(), params.data() + params.size()));
    ASSERT_TRUE(snapshots_->write(snapshot).ok());
  }

  void publish_state(std::size_t k, std::vector<std::int16_t> parent = {}) {
    publish_state_of(k, 0, scene::Split::kTrain, std::move(parent));
  }
  void publish_state_of(std::size_t k, std::int32_t session, scene::Split split,
                        std::vector<std::int16_t> parent = {}) {
    msg::GraphState state;
    state.household("household0");
    state.session(session);
    state.split(dds::split_octet(split));
    state.day(3);
    state.tick(static_cast<std::uint32_t>(k));
    state.time_min(times_[k]);
    state.seq(k + 1);
    state.parent(parent.empty() ? dds::to_wire(states_[k]) : std::move(parent));
    ASSERT_TRUE(states_writer_->write(state).ok());
  }

  // Tick k of the fixture's day as streak-graph publishes it on a test day of session 0: tick k's
  // state is sample k's before-state; the last tick, the last sample's after-state, ends the day.
  void publish_day_tick(std::size_t k) {
    const std::size_t n_samples = day_.samples.size();
    msg::GraphState state;
    state.household("household0");
    state.session(0);
    state.split(dds::split_octet(scene::Split::kTest));
    state.day(3);
    state.tick(static_cast<std::uint32_t>(k));
    state.time_min(k < n_samples ? times_[k] : day_.samples.back().time_min);
    state.seq(k + 1);
    state.parent(dds::to_wire(k < n_samples ? states_[k] : day_.samples.back().after));
    state.day_end(k == n_samples);
    ASSERT_TRUE(states_writer_->write(state).ok());
  }

  // The offline evaluation of `gtm` on the fixture's day, per lookahead.
  std::vector<eval::OutcomeCounts> offline_counts(model::Gtm<float>& gtm) const {
    learn::GtmPredictor predictor(gtm, "streak");
    return eval::evaluate(predictor, std::span(&day_, 1), vocabulary_.dynamic_mask(), {})
        .by_lookahead;
  }

  static std::vector<eval::OutcomeCounts> counts_of(const msg::DayScore& score) {
    std::vector<eval::OutcomeCounts> counts;
    for (const msg::OutcomeCounts& c : score.by_lookahead()) {
      counts.push_back({static_cast<std::int64_t>(c.n_moved_correct()),
                        static_cast<std::int64_t>(c.n_moved_wrong()),
                        static_cast<std::int64_t>(c.n_moved_missed()),
                        static_cast<std::int64_t>(c.n_unmoved_wrong()),
                        static_cast<std::int64_t>(c.n_unmoved_correct())});
    }
    return counts;
  }

  void restart_service(const services::PredictConfig& config) {
    services::PredictConfig restarted_config = config;
    restarted_config.data_dir = data_.path();
    auto restarted = services::PredictService::create(*service_ctx_, restarted_config);
    ASSERT_TRUE(restarted.ok()) << restarted.error().message;
    sut_ = std::move(*restarted);
    background_ = std::make_unique<testing::Background<services::PredictService>>(*sut_);
  }

  void stop_service() {
    background_->stop();
    ASSERT_TRUE(background_->ok());
    background_.reset();
    sut_.reset();
  }

  void publish_request(std::uint64_t id, std::uint32_t n_steps, std::size_t k,
                       std::vector<std::int16_t> parent = {}) {
    msg::PredictionRequest request;
    request.household("household0");
    request.request_id(id);
    request.time_min(times_[k]);
    request.n_steps(n_steps);
    request.parent(parent.empty() ? dds::to_wire(states_[k]) : std::move(parent));
    ASSERT_TRUE(requests_writer_->write(request).ok());
  }

  bool wait_predictions(std::size_t n) {
    return wait_until([&] { return predictions_->size() >= n; }, kWait);
  }

  // The predictions so far: tick k answered by model version versions[k], with the rollout of
  // models[versions[k] - 1] (version 0, no model: no relocations).
  void expect_answered_by(const std::vector<std::uint32_t>& versions,
                          const std::vector<model::Gtm<float>*>& models) {
    const auto predictions = predictions_->items();
    ASSERT_EQ(predictions.size(), versions.size());
    for (std::size_t k = 0; k < versions.size(); ++k) {
      SCOPED_TRACE(k);
      EXPECT_EQ(predictions[k].tick(), k);
      EXPECT_EQ(predictions[k].model_version(), versions[k]);
      if (versions[k] == 0) {  // no model: no relocations
        EXPECT_TRUE(predictions[k].relocations().empty());
        continue;
      }
      expect_same(
          reference_rollout(*models[versions[k] - 1], vocabulary_, states_[k], times_[k], 12, 0.0),
          predictions[k].relocations());
    }
  }

  static void expect_same(const std::vector<msg::ObjectRelocation>& expected,
                          const std::vector<msg::ObjectRelocation>& actual) {
    ASSERT_EQ(expected.size(), actual.size());
    for (std::size_t m = 0; m < expected.size(); ++m) {
      SCOPED_TRACE(m);
      EXPECT_EQ(expected[m].node(), actual[m].node());
      EXPECT_EQ(expected[m].object_id(), actual[m].object_id());
      EXPECT_EQ(expected[m].from_node(), actual[m].from_node());
      EXPECT_EQ(expected[m].to_node(), actual[m].to_node());
      EXPECT_EQ(expected[m].probability(), actual[m].probability());  // same floats, same code
      EXPECT_EQ(expected[m].step(), actual[m].step());
      EXPECT_EQ(expected[m].minutes_ahead(), actual[m].minutes_ahead());
    }
  }

  testing::TempDir data_;
  scene::Vocabulary vocabulary_;
  scene::Day day_;  // the first training day of the synthetic household
  std::unique_ptr<model::DynamicMask> mask_;
  std::vector<scene::ParentVector> states_;
  std::vector<double> times_;
  std::unique_ptr<dds::ServiceContext> service_ctx_;
  std::unique_ptr<dds::ServiceContext> probe_ctx_;
  std::unique_ptr<Collector<msg::RelocationPredictionPubSubType>> predictions_;
  std::unique_ptr<Collector<msg::RejectPubSubType>> rejects_;
  std::unique_ptr<Collector<msg::DayScorePubSubType>> day_scores_;
  std::unique_ptr<dds::ServiceContext> first_probe_ctx_;  // declared before the writer on it
  std::unique_ptr<dds::Writer<msg::ModelSnapshotPubSubType>> snapshots_;
  std::unique_ptr<dds::Writer<msg::GraphStatePubSubType>> states_writer_;
  std::unique_ptr<dds::Writer<msg::PredictionRequestPubSubType>> requests_writer_;
  std::unique_ptr<services::PredictService> sut_;
  std::unique_ptr<testing::Background<services::PredictService>> background_;
};

TEST_F(PredictServiceTest, EveryStateTickGetsOnePredictionEvenBeforeAnyModel) {
  start(150);
  const std::size_t n = 20;
  for (std::size_t k = 0; k < n; ++k) publish_state(k);
  ASSERT_TRUE(wait_predictions(n));
  const auto predictions = predictions_->items();
  ASSERT_EQ(predictions.size(), n);
  for (std::size_t k = 0; k < n; ++k) {
    SCOPED_TRACE(k);
    EXPECT_EQ(predictions[k].household(), "household0");
    EXPECT_EQ(predictions[k].request_id(), 0u);
    EXPECT_EQ(predictions[k].day(), 3);
    EXPECT_EQ(predictions[k].tick(), k);
    EXPECT_EQ(predictions[k].time_min(), times_[k]);
    EXPECT_EQ(predictions[k].model_version(), 0u);
    EXPECT_TRUE(predictions[k].relocations().empty());
  }
  EXPECT_EQ(sut_->counts().n_states, n);
  EXPECT_EQ(sut_->n_rejected(), 0u);
}

TEST_F(PredictServiceTest, RelocationsEqualARolloutOfTheModelLibrary) {
  start(151);
  model::Gtm<float> reference = sticky_model(3);
  publish_model(1, reference.params());
  ASSERT_TRUE(wait_until([&] { return sut_->model_version() == 1; }, kWait));
  const std::size_t n = 12;
  for (std::size_t k = 0; k < n; ++k) publish_state(k);
  ASSERT_TRUE(wait_predictions(n));
  const auto predictions = predictions_->items();
  std::set<std::uint32_t> steps;
  for (std::size_t k = 0; k < n; ++k) {
    SCOPED_TRACE(k);
    EXPECT_EQ(predictions[k].model_version(), 1u);
    expect_same(reference_rollout(reference, vocabulary_, states_[k], times_[k], 12, 0.0),
                predictions[k].relocations());
    for (const auto& move : predictions[k].relocations()) steps.insert(move.step());
  }
  EXPECT_GE(steps.size(), 4u);  // the comparison covers moves at several rollout steps
}

TEST_F(PredictServiceTest, HandBuiltModelPredictsTheOneCertainMove) {
  // Only the influence unit 0 of the pair (mug, target) fires: relu(10 + 10 - 15) = 5, which
  // reaches the logit z = 10 relu(x_ij[0]) = 50 through U1's pair columns; every other logit is
  // 0, so the mug moves to the target with p = 1 / (1 + (n_allowed - 1) e^-50) ~ 1 and every other
  // node's best move has p = 1 / n_allowed < 0.5 = threshold.
  services::PredictConfig config;
  config.rule.threshold = 0.5;
  spdlog::set_level(spdlog::level::debug);  // exercises the per-relocation log line
  start(152, config);
  const scene::ParentVector& state = states_[0];
  const std::int32_t n = vocabulary_.size();
  const std::int32_t mug = vocabulary_.evaluated_nodes().front();
  std::int32_t target = 0;
  while (target == mug || target == state[static_cast<std::size_t>(mug)]) ++target;
  model::Gtm<float> hand(*mask_, Eigen::VectorXf::Zero(model::ParamLayout(n).n_params()));
  auto blocks = hand.blocks();
  blocks.w1(0, mug) = 10.0F;
  blocks.w1(0, n + target) = 10.0F;
  blocks.b1(0) = -15.0F;
  blocks.w2(0, 0) = 1.0F;
  blocks.u1(0, model::kMsgPair + 0) = 1.0F;
  blocks.u2(0, 0) = 10.0F;
  publish_model(1, hand.params());
  ASSERT_TRUE(wait_until([&] { return sut_->model_version() == 1; }, kWait));
  publish_state(0);
  ASSERT_TRUE(wait_predictions(1));
  const auto relocations = predictions_->items().front().relocations();
  expect_same(reference_rollout(hand, vocabulary_, state, times_[0], 12, 0.5), relocations);
  ASSERT_EQ(relocations.size(), 1u);
  EXPECT_EQ(relocations[0].node(), mug);
  EXPECT_EQ(relocations[0].object_id(), vocabulary_.node(mug).id);
  EXPECT_EQ(relocations[0].from_node(), state[static_cast<std::size_t>(mug)]);
  EXPECT_EQ(relocations[0].to_node(), target);
  EXPECT_NEAR(relocations[0].probability(), 1.0F, 1e-6F);
  EXPECT_EQ(relocations[0].step(), 0u);
  EXPECT_EQ(relocations[0].minutes_ahead(), 10.0F);
  spdlog::set_level(spdlog::level::info);
}

TEST_F(PredictServiceTest, NewestModelIsUsedAsSoonAsItArrives) {
  // v1 is published before the service exists: the late joiner gets it from the durable topic.
  probe_ctx_ = testing::loopback_context(153, "test-probe");
  ASSERT_TRUE(probe_ctx_);
  ensure_snapshot_writer();
  model::Gtm<float> v1 = sticky_model(11);
  model::Gtm<float> v2 = sticky_model(12);
  publish_model(1, v1.params());
  first_probe_ctx_ = std::move(probe_ctx_);  // the snapshot writer's participant stays alive
  start(153);
  ASSERT_TRUE(wait_until([&] { return sut_->model_version() == 1; }, kWait));
  for (std::size_t k = 0; k < 3; ++k) publish_state(k);
  ASSERT_TRUE(wait_predictions(3));
  publish_model(2, v2.params());
  ASSERT_TRUE(wait_until([&] { return sut_->model_version() == 2; }, kWait));
  for (std::size_t k = 3; k < 6; ++k) publish_state(k);
  ASSERT_TRUE(wait_predictions(6));
  const auto predictions = predictions_->items();
  for (std::size_t k = 0; k < 6; ++k) {
    SCOPED_TRACE(k);
    model::Gtm<float>& used = k < 3 ? v1 : v2;
    EXPECT_EQ(predictions[k].model_version(), k < 3 ? 1u : 2u);
    expect_same(reference_rollout(used, vocabulary_, states_[k], times_[k], 12, 0.0),
                predictions[k].relocations());
  }
  EXPECT_EQ(sut_->counts().n_models, 2u);
  // The two models disagree on these states, so the versions above are not interchangeable.
  std::size_t n_differ = 0;
  for (std::size_t k = 3; k < 6; ++k) {
    const auto a = reference_rollout(v1, vocabulary_, states_[k], times_[k], 12, 0.0);
    const auto b = reference_rollout(v2, vocabulary_, states_[k], times_[k], 12, 0.0);
    n_differ += a.size() != b.size() ||
                !std::equal(a.begin(), a.end(), b.begin(), [](const auto& x, const auto& y) {
                  return x.node() == y.node() && x.to_node() == y.to_node() && x.step() == y.step();
                });
  }
  EXPECT_GT(n_differ, 0u);
}

// The stale-model bug across hosts: the snapshot of session 1 (v2) reaches predict after that
// session's test-day states. With await_model they wait for it, in order, and so does every
// state behind them; session 1's training days and session 0's test days need only v1.
TEST_F(PredictServiceTest, AwaitModelHoldsTestDayStatesUntilTheirSessionsModelIsInUse) {
  services::PredictConfig config;
  config.await_model = true;
  start(160, config);
  model::Gtm<float> v1 = sticky_model(21);
  model::Gtm<float> v2 = sticky_model(22);
  publish_model(1, v1.params());
  publish_state_of(0, 0, scene::Split::kTest);   // session 0's test day: v1 serves it
  publish_state_of(1, 1, scene::Split::kTrain);  // session 1's training days: v1 too
  ASSERT_TRUE(wait_predictions(2));
  publish_state_of(2, 1, scene::Split::kTest);  // needs v2
  publish_state_of(3, 1, scene::Split::kTest);
  publish_state_of(4, 2, scene::Split::kTrain);  // behind them: keeps its place
  // All three arrived and wait: nothing was answered with v1.
  ASSERT_TRUE(wait_until([&] { return sut_->counts().n_held == 3; }, kWait));
  EXPECT_EQ(sut_->counts().n_states, 2u);
  publish_model(2, v2.params());
  ASSERT_TRUE(wait_predictions(5));
  expect_answered_by({1, 1, 2, 2, 2}, {&v1, &v2});
  EXPECT_EQ(sut_->counts().n_held, 0u);
}

// The stale model across hosts seen with packet loss: the next session's snapshot (v2) reaches
// predict before the test-day states of session 0, even before v1. Each test day is still
// answered by its own session's model, and the training days of session 1 by v1.
TEST_F(PredictServiceTest, AwaitModelAnswersEachSessionsTestDaysWithItsModelWhenANewerCameFirst) {
  services::PredictConfig config;
  config.await_model = true;
  start(182, config);
  model::Gtm<float> v1 = sticky_model(23);
  model::Gtm<float> v2 = sticky_model(24);
  publish_model(2, v2.params());
  // Each delivered before the next: the arrival order is the test's.
  ASSERT_TRUE(snapshots_->wait_for_acknowledgments(kWait));
  publish_model(1, v1.params());
  ASSERT_TRUE(snapshots_->wait_for_acknowledgments(kWait));
  publish_state_of(0, 0, scene::Split::kTest);
  publish_state_of(1, 0, scene::Split::kTest);
  publish_state_of(2, 1, scene::Split::kTrain);
  publish_state_of(3, 1, scene::Split::kTest);
  ASSERT_TRUE(wait_predictions(4));
  expect_answered_by({1, 1, 1, 2}, {&v1, &v2});
  EXPECT_EQ(sut_->counts().n_models, 2u);
}

// Live mode's days are all training days: a predictor that lags behind a burst of states gets
// the model of session 0 (v1) while session 0's last states still wait, and must answer them
// with no model (v0), and session 1's first state only once v1 is in use, not before it came.
TEST_F(PredictServiceTest, AwaitModelAnswersTrainingDaysWithTheModelOfTheSessionsBefore) {
  services::PredictConfig config;
  config.await_model = true;
  start(186, config);
  model::Gtm<float> v1 = sticky_model(25);
  publish_model(1, v1.params());
  ASSERT_TRUE(snapshots_->wait_for_acknowledgments(kWait));
  publish_state_of(0, 0, scene::Split::kTrain);  // learned by v1: not by it
  publish_state_of(1, 1, scene::Split::kTrain);
  ASSERT_TRUE(wait_predictions(2));
  expect_answered_by({0, 1}, {&v1});
  publish_state_of(2, 2, scene::Split::kTrain);  // needs v2, which is not out
  ASSERT_TRUE(wait_until([&] { return sut_->counts().n_held == 1; }, kWait));
  EXPECT_EQ(sut_->counts().n_states, 2u);
}

// The hold is bounded: without its model the held state is never answered by another one, and
// the service fails, naming the model it waited for.
TEST_F(PredictServiceTest, AwaitModelFailsWhenTheSessionsModelNeverComes) {
  services::PredictConfig config;
  config.await_model = true;
  config.await_timeout_s = 0.2;
  start(181, config);
  publish_state_of(0, 1, scene::Split::kTest);  // needs v2; no model at all is out
  ASSERT_TRUE(wait_until([&] { return background_->finished(); }, kWait));
  EXPECT_FALSE(background_->ok());
  EXPECT_EQ(sut_->counts().n_states, 0u);
  EXPECT_EQ(predictions_->size(), 0u);
  background_.reset();  // it failed as it should: TearDown expects a clean run otherwise
}

// Without await_model (live use) a state is answered at once by the model in use.
TEST_F(PredictServiceTest, WithoutAwaitModelTestDayStatesAreAnsweredByTheModelInUse) {
  start(161);
  publish_state_of(0, 0, scene::Split::kTrain);  // before any model: v0
  ASSERT_TRUE(wait_predictions(1));
  publish_model(1, sticky_model(21).params());
  ASSERT_TRUE(wait_until([&] { return sut_->model_version() == 1; }, kWait));
  // Session 1's test day would await v2; live, the model in use (v1) answers it at once.
  publish_state_of(1, 1, scene::Split::kTest);
  ASSERT_TRUE(wait_predictions(2));
  EXPECT_EQ(predictions_->items()[0].model_version(), 0u);
  EXPECT_EQ(predictions_->items()[1].model_version(), 1u);
}

TEST_F(PredictServiceTest, RequestsAreAnsweredWithTheirIdAndSteps) {
  start(154);
  model::Gtm<float> reference = sticky_model(5);
  publish_model(1, reference.params());
  ASSERT_TRUE(wait_until([&] { return sut_->model_version() == 1; }, kWait));
  publish_request(7, 3, 4);
  publish_request(8, 12, 5);
  publish_request(9, 1, 6);
  ASSERT_TRUE(wait_predictions(3));
  const auto predictions = predictions_->items();
  const std::uint64_t ids[] = {7, 8, 9};
  const int steps[] = {3, 12, 1};
  for (std::size_t r = 0; r < 3; ++r) {
    SCOPED_TRACE(r);
    EXPECT_EQ(predictions[r].request_id(), ids[r]);
    EXPECT_EQ(predictions[r].time_min(), times_[4 + r]);
    EXPECT_EQ(predictions[r].model_version(), 1u);
    expect_same(
        reference_rollout(reference, vocabulary_, states_[4 + r], times_[4 + r], steps[r], 0.0),
        predictions[r].relocations());
    for (const auto& move : predictions[r].relocations()) {
      EXPECT_LT(move.step(), static_cast<std::uint32_t>(steps[r]));
    }
  }
  EXPECT_EQ(sut_->counts().n_requests, 3u);
}

TEST_F(PredictServiceTest, BadInputIsRejectedAndCountedAndTheServiceKeepsAnswering) {
  start(155);
  model::Gtm<float> good = seeded_model(9);
  publish_model(1, good.params());
  ASSERT_TRUE(wait_until([&] { return sut_->model_version() == 1; }, kWait));
  const auto n = static_cast<std::int16_t>(vocabulary_.size());
  std::vector<std::int16_t> short_state = dds::to_wire(states_[0]);
  short_state.pop_back();
  std::vector<std::int16_t> out_of_range = dds::to_wire(states_[0]);
  out_of_range[3] = n;
  std::vector<std::int16_t> parentless = dds::to_wire(states_[0]);
  parentless[static_cast<std::size_t>(vocabulary_.evaluated_nodes().front())] = -1;
  // Three ticks (seqs 1-3), each broken another way.
  publish_state(0, short_state);
  publish_state(1, out_of_range);
  publish_state(2, parentless);
  publish_request(1, 0, 0);
  publish_request(2, 13, 0);
  publish_request(0, 5, 0);
  publish_request(3, 5, 0, short_state);
  ASSERT_TRUE(wait_until([&] { return sut_->n_rejected() == 7; }, kWait));
  // Snapshots of the wrong size: each rejected, the previous model stays in use.
  Eigen::VectorXf too_short = good.params().head(good.params().size() - 1);
  publish_model(2, too_short);
  ASSERT_TRUE(wait_until([&] { return sut_->n_rejected() == 8; }, kWait));
  publish_model(2, good.params(), static_cast<std::uint32_t>(n) + 1);
  ASSERT_TRUE(wait_until([&] { return sut_->n_rejected() == 9; }, kWait));
  EXPECT_EQ(sut_->model_version(), 1u);

  publish_state(3);
  publish_request(4, 2, 2);
  ASSERT_TRUE(wait_predictions(2));
  const auto predictions = predictions_->items();
  ASSERT_EQ(predictions.size(), 2u);
  EXPECT_EQ(predictions[0].request_id(), 0u);
  EXPECT_EQ(predictions[0].model_version(), 1u);
  EXPECT_EQ(predictions[1].request_id(), 4u);
  expect_same(reference_rollout(good, vocabulary_, states_[3], times_[3], 12, 0.0),
              predictions[0].relocations());

  ASSERT_TRUE(wait_until([&] { return rejects_->size() == 9; }, kWait));
  const char* reasons[] = {"entries, expected", "outside [-1",          "has no parent",
                           "n_steps 0 outside", "n_steps 13 outside",   "request_id 0",
                           "entries, expected", "parameters, expected", "n_nodes"};
  const auto rejects = rejects_->items();
  for (std::size_t r = 0; r < 9; ++r) {
    SCOPED_TRACE(r);
    EXPECT_EQ(rejects[r].service(), "predict");
    EXPECT_NE(rejects[r].reason().find(reasons[r]), std::string::npos) << rejects[r].reason();
    EXPECT_EQ(rejects[r].n_rejected(), r + 1);
  }
  EXPECT_EQ(rejects[0].topic(), dds::topics::kGraphStates.name);
  EXPECT_EQ(rejects[3].topic(), dds::topics::kPredictionRequests.name);
  EXPECT_EQ(rejects[7].topic(), dds::topics::kModelSnapshots.name);
}

// The forgeries of issue 8: all weights zero with an older (then the same) version, and a newer
// version with a weight of 1e30. Each is rejected and the genuine model keeps predicting.
TEST_F(PredictServiceTest, ForgedSnapshotsAreNeverAdopted) {
  start(159);
  model::Gtm<float> genuine = sticky_model(21);
  publish_model(3, genuine.params());
  ASSERT_TRUE(wait_until([&] { return sut_->model_version() == 3; }, kWait));
  const Eigen::VectorXf zeros = Eigen::VectorXf::Zero(genuine.params().size());
  publish_model(1, zeros);
  ASSERT_TRUE(wait_until([&] { return sut_->n_rejected() == 1; }, kWait));
  publish_model(3, zeros);
  ASSERT_TRUE(wait_until([&] { return sut_->n_rejected() == 2; }, kWait));
  Eigen::VectorXf huge = genuine.params();
  huge(7) = 1e30F;
  publish_model(4, huge);
  ASSERT_TRUE(wait_until([&] { return sut_->n_rejected() == 3; }, kWait));
  EXPECT_EQ(sut_->model_version(), 3u);
  EXPECT_EQ(sut_->counts().n_models, 1u);

  publish_state(0);
  ASSERT_TRUE(wait_predictions(1));
  const auto prediction = predictions_->items().front();
  EXPECT_EQ(prediction.model_version(), 3u);
  expect_same(reference_rollout(genuine, vocabulary_, states_[0], times_[0], 12, 0.0),
              prediction.relocations());
  ASSERT_TRUE(wait_until([&] { return rejects_->size() == 3; }, kWait));
  const char* reasons[] = {"not newer than v3", "not newer than v3", "parameter 7 = 1e+30"};
  const auto rejects = rejects_->items();
  for (std::size_t r = 0; r < 3; ++r) {
    SCOPED_TRACE(r);
    EXPECT_EQ(rejects[r].topic(), dds::topics::kModelSnapshots.name);
    EXPECT_NE(rejects[r].reason().find(reasons[r]), std::string::npos) << rejects[r].reason();
  }
}

// A snapshot whose version is not its session + 1 (a huge version, say, that would block every
// later model) is rejected, and the next genuine model is adopted.
TEST_F(PredictServiceTest, ASnapshotWhoseVersionIsNotItsSessionPlusOneIsRejected) {
  start(194);
  model::Gtm<float> genuine = sticky_model(21);
  publish_snapshot(4'000'000'000U, 2, genuine.params());
  ASSERT_TRUE(wait_until([&] { return sut_->n_rejected() == 1; }, kWait));
  publish_model(3, genuine.params());
  ASSERT_TRUE(wait_until([&] { return sut_->model_version() == 3; }, kWait));
  ASSERT_TRUE(wait_until([&] { return rejects_->size() == 1; }, kWait));
  EXPECT_NE(rejects_->items()[0].reason().find("version is its session + 1"), std::string::npos)
      << rejects_->items()[0].reason();
}

// A snapshot of a session the states have not reached (here a forged huge version that is its
// session + 1, from a writer with the train role) waits and does not block the genuine models
// behind it: once the states reach session 1, v2 serves them.
TEST_F(PredictServiceTest, ASnapshotAheadOfTheStatesWaitsAndTheGenuineModelsAreAdopted) {
  start(197);
  model::Gtm<float> genuine = sticky_model(21);
  publish_state_of(0, 0, scene::Split::kTrain);
  ASSERT_TRUE(wait_predictions(1));
  publish_snapshot(60'000, 59'999, genuine.params());
  publish_model(1, genuine.params());
  ASSERT_TRUE(wait_until([&] { return sut_->model_version() == 1; }, kWait));
  publish_state_of(1, 1, scene::Split::kTrain);
  ASSERT_TRUE(wait_predictions(2));
  publish_model(2, genuine.params());
  ASSERT_TRUE(wait_until([&] { return sut_->model_version() == 2; }, kWait));
  publish_state_of(2, 1, scene::Split::kTest);
  ASSERT_TRUE(wait_predictions(3));
  const auto predictions = predictions_->items();
  EXPECT_EQ(predictions[1].model_version(), 1u);
  EXPECT_EQ(predictions[2].model_version(), 2u);
  EXPECT_EQ(sut_->counts().n_models, 2u);
  EXPECT_EQ(sut_->n_rejected(), 0u);
}

// The answered marks persist (--state): a restarted predictor gets the recent states again from
// the graph's durable state stream and answers exactly those it had not, and counts a tick that
// never arrived.
TEST_F(PredictServiceTest, ARestartedPredictorAnswersTheTicksItMissedAndNothingTwice) {
  services::PredictConfig config;
  config.state_path = (data_.path() / "predict-state.json").string();
  start(163, config);
  for (std::size_t k = 0; k < 3; ++k) publish_state(k);
  ASSERT_TRUE(wait_predictions(3));
  background_->stop();
  ASSERT_TRUE(background_->ok());
  background_.reset();
  sut_.reset();

  publish_state(3);  // while it is down
  publish_state(4);
  config.data_dir = data_.path();
  auto restarted = services::PredictService::create(*service_ctx_, config);
  ASSERT_TRUE(restarted.ok()) << restarted.error().message;
  sut_ = std::move(*restarted);
  background_ = std::make_unique<testing::Background<services::PredictService>>(*sut_);
  ASSERT_TRUE(wait_predictions(5));
  ASSERT_TRUE(wait_until([&] { return sut_->counts().n_repeated == 3; }, kWait));
  publish_state(6);  // seq 7: seq 6 never comes
  ASSERT_TRUE(wait_predictions(6));
  ASSERT_TRUE(wait_until([&] { return rejects_->size() == 1; }, kWait));
  EXPECT_EQ(sut_->counts().n_missed, 1u);
  EXPECT_EQ(sut_->counts().n_states, 3u);  // this run's answers: ticks 3, 4 and 6
  std::vector<std::uint32_t> ticks;
  for (const auto& prediction : predictions_->items()) ticks.push_back(prediction.tick());
  EXPECT_EQ(ticks, (std::vector<std::uint32_t>{0, 1, 2, 3, 4, 6}));
  EXPECT_NE(rejects_->items()[0].reason().find("1 ticks never arrived"), std::string::npos)
      << rejects_->items()[0].reason();
}

TEST_F(PredictServiceTest, ADaysScoreEqualsTheOfflineEvaluationAndIsStored) {
  services::PredictConfig config;
  config.await_model = true;  // every tick of the test day by model v1
  config.scores_path = (data_.path() / "scores.db").string();
  start(176, config);
  model::Gtm<float> reference = sticky_model(3);
  publish_model(1, reference.params());
  for (std::size_t k = 0; k <= day_.samples.size(); ++k) publish_day_tick(k);
  ASSERT_TRUE(wait_until([&] { return day_scores_->size() == 1; }, kWait));

  const msg::DayScore score = day_scores_->items().front();
  EXPECT_EQ(score.household(), "household0");
  EXPECT_EQ(score.split(), dds::split_octet(scene::Split::kTest));
  EXPECT_EQ(score.day(), 3);
  EXPECT_EQ(score.model_version(), 1u);
  EXPECT_EQ(score.n_ticks(), day_.samples.size());  // the last tick has no sample after it
  const std::vector<eval::OutcomeCounts> expected = offline_counts(reference);
  EXPECT_EQ(counts_of(score), expected);
  EXPECT_GT(expected[0].n_moved(), 0);  // the day has moves to score, and predictions
  EXPECT_GT(expected.back().n_moved_correct + expected.back().n_moved_wrong +
                expected.back().n_unmoved_wrong,
            0);

  stop_service();  // the store is written once the score is published
  auto store = store::ScoreStore::open(config.scores_path, vocabulary_.size());
  ASSERT_TRUE(store.ok()) << store.error().message;
  auto stored = (*store)->day_scores();
  ASSERT_TRUE(stored.ok()) << stored.error().message;
  ASSERT_EQ(stored->size(), 1u);
  EXPECT_EQ(stored->front().by_lookahead, expected);
  EXPECT_TRUE((*store)->open_day()->pending.empty());
}

TEST_F(PredictServiceTest, ARestartInTheMiddleOfADayLosesNoScore) {
  services::PredictConfig config;
  config.await_model = true;
  config.state_path = (data_.path() / "predict-state.json").string();
  config.scores_path = (data_.path() / "scores.db").string();
  start(177, config);
  model::Gtm<float> reference = sticky_model(3);
  publish_model(1, reference.params());
  const std::size_t n_ticks = day_.samples.size() + 1;
  const std::size_t n_before = n_ticks / 2;
  for (std::size_t k = 0; k < n_before; ++k) publish_day_tick(k);
  ASSERT_TRUE(wait_predictions(n_before));
  stop_service();
  {
    auto store = store::ScoreStore::open(config.scores_path, vocabulary_.size());
    ASSERT_TRUE(store.ok()) << store.error().message;
    EXPECT_FALSE((*store)->open_day()->pending.empty());  // stopped with predictions pending
  }

  publish_day_tick(n_before);  // while it is down
  restart_service(config);
  for (std::size_t k = n_before + 1; k < n_ticks; ++k) publish_day_tick(k);
  ASSERT_TRUE(wait_until([&] { return day_scores_->size() == 1; }, kWait));
  const msg::DayScore score = day_scores_->items().front();
  EXPECT_EQ(score.model_version(), 1u);
  EXPECT_EQ(score.n_ticks(), day_.samples.size());
  EXPECT_EQ(counts_of(score), offline_counts(reference));
  EXPECT_EQ(sut_->counts().n_day_scores, 1u);
}

}  // namespace
}  // namespace streak
