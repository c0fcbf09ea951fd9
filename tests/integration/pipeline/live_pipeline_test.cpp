// SPDX-License-Identifier: Apache-2.0
// Live mode through the five services in one test process (each on its own participant, over
// loopback on a private domain): streak-robot-sim plays synthetic households as a robot would
// (what it sees change, stamped by its clock, and the clock), ingest cuts the days at 05:00 and
// closes a learning session every few days or at a new household. The memory and the weights
// after the last session must equal, bit for bit, those of the offline learning core fed the
// same live days (the robot's script through LiveDays, the scene library's samples). Two
// households of four days check the sessions a new household closes; twelve days of one habitual
// household, each session's model awaited before the next day, check that the online score
// rises night after night.
#include <algorithm>
#include <cstdio>
#include <optional>

#include <fmt/format.h>

#include "buffer_service.hpp"
#include "dds_test_support.hpp"
#include "graph_service.hpp"
#include "ingest_service.hpp"
#include "live_script.hpp"
#include "offline_learning.hpp"
#include "predict_service.hpp"
#include "robot_simulator.hpp"
#include "streak/dds/wire.hpp"
#include "streak/eval/evaluation.hpp"
#include "streak/scene/dataset.hpp"
#include "streak/scene/live_recorder.hpp"
#include "synthetic_fixture.hpp"
#include "train_service.hpp"

namespace streak {
namespace {

using testing::Collector;
using testing::wait_until;

constexpr int kDomain = 165;
constexpr int kCurveDomain = 169;

class LivePipelineTest : public ::testing::Test {
 protected:
  // n_households synthetic households of n_days days each, n_epochs per session.
  void prepare(std::int32_t n_households, std::int32_t n_days, std::int32_t days_per_session,
               std::int32_t n_epochs) {
    auto dataset = testing::write_synthetic(dir_.path() / "data", n_households, n_days, 0);
    ASSERT_TRUE(dataset.ok()) << dataset.error().message;
    dataset_ = std::move(*dataset);
    live_.day_start_min = 300.0;
    live_.days_per_session = days_per_session;
    config_ = *learn::strategy_preset("streak");
    config_.n_epochs = n_epochs;
    config_.seed = 3;
    robot_.data_dir = data();
    robot_.days = robot_sim::DaySelection::kTrain;
  }
  std::string data() const { return (dir_.path() / "data").string(); }

  // prepare(), then the live days the robot's script makes (recorder_) and their closed
  // sessions as households of training days, in session order (sessions_).
  void plan(std::int32_t n_households, std::int32_t n_days, std::int32_t days_per_session,
            std::int32_t n_epochs) {
    prepare(n_households, n_days, days_per_session, n_epochs);
    if (HasFatalFailure()) return;
    testing::record_live_days(dataset_, live_, robot_, recorder_);
    if (HasFatalFailure()) return;
    testing::closed_live_sessions(recorder_, dataset_, sessions_);
  }

  // The five services and the robot, each on its own participant of domain, running until the
  // robot has played everything and the model of the n_sessions-th session is out.
  void run_pipeline(int domain, std::size_t n_sessions, bool await_model) {
    probe_ = testing::loopback_context(domain, "echo");
    ASSERT_TRUE(probe_);
    snapshots_.emplace(*probe_, dds::topics::kModelSnapshots);
    rejects_.emplace(*probe_, dds::topics::kRejects);
    predictions_.emplace(*probe_, dds::topics::kPredictions);
    day_scores_.emplace(*probe_, dds::topics::kDayScores);
    auto context = [&](const char* name) -> dds::ServiceContext& {
      contexts_.push_back(testing::loopback_context(domain, name));
      return *contexts_.back();
    };
    services::BufferServiceConfig buffer_config;
    buffer_config.data_dir = data();
    buffer_config.db_path = (dir_.path() / "buffer.db").string();
    buffer_config.strategy = config_.strategy;
    buffer_config.buffer = config_.buffer;
    buffer_config.seed = config_.seed;
    auto buffer = services::BufferService::create(context("buffer"), buffer_config);
    ASSERT_TRUE(buffer.ok()) << buffer.error().message;
    buffer_ = std::move(*buffer);
    services::TrainServiceConfig train_config;
    train_config.data_dir = data();
    train_config.checkpoint_dir = dir_.path() / "checkpoints";
    train_config.training = config_;
    auto train = services::TrainService::create(context("train"), train_config);
    ASSERT_TRUE(train.ok()) << train.error().message;
    train_ = std::move(*train);
    services::PredictConfig predict_config;
    predict_config.data_dir = data();
    predict_config.await_model = await_model;
    auto predict = services::PredictService::create(context("predict"), predict_config);
    ASSERT_TRUE(predict.ok()) << predict.error().message;
    predict_ = std::move(*predict);
    services::GraphConfig graph_config;
    graph_config.data_dir = data();
    graph_config.state_readers.n_readers = 1;  // the predictor
    auto graph = services::GraphService::create(context("graph"), graph_config);
    ASSERT_TRUE(graph.ok()) << graph.error().message;
    graph_ = std::move(*graph);
    services::IngestConfig ingest_config;
    ingest_config.data_dir = data();
    ingest_config.live = true;
    ingest_config.live_options = live_;
    ingest_config.state_path = (dir_.path() / "ingest.sqlite").string();
    ingest_config.await_model = await_model;
    auto ingest = services::IngestService::create(context("ingest"), ingest_config);
    ASSERT_TRUE(ingest.ok()) << ingest.error().message;
    ingest_ = std::move(*ingest);
    auto robot = robot_sim::RobotSimulator::create(context("robot"), robot_);
    ASSERT_TRUE(robot.ok()) << robot.error().message;
    robot_sim_ = std::move(*robot);

    buffer_thread_.emplace(*buffer_);
    train_thread_.emplace(*train_);
    predict_thread_.emplace(*predict_);
    graph_thread_.emplace(*graph_);
    ingest_thread_.emplace(*ingest_);
    // Ingest's side of the robot's match too: the robot starts writing once its own side is.
    ASSERT_TRUE(wait_until([&] {
      return graph_->n_observation_writers() > 0 && predict_->n_state_writers() > 0 &&
             predict_->n_prediction_readers() > 0 && ingest_->n_raw_writers() > 0;
    }));
    robot_thread_.emplace(*robot_sim_);
    ASSERT_TRUE(wait_until([&] { return robot_thread_->finished(); }, std::chrono::seconds(240)));
    ASSERT_TRUE(robot_thread_->ok());
    ASSERT_TRUE(
        wait_until([&] { return snapshots_->size() >= n_sessions; }, std::chrono::seconds(240)));
    ASSERT_TRUE(wait_until([&] {
      auto log = buffer_->store().memory_log();
      return log.ok() && !log->empty() &&
             log->back().after_session == static_cast<std::int32_t>(n_sessions) - 1;
    }));
    EXPECT_EQ(rejects_->size(), 0U);
    EXPECT_GT(predictions_->size(), 0U);
  }

  // The offline core on the same live days, seed and settings: the last model and the memory
  // must be the pipeline's, bit for bit.
  void expect_offline_equality(const std::vector<scene::Household>& sessions) {
    testing::OfflineLearning offline;
    testing::learn_sessions_offline(dataset_.vocabulary, sessions, config_, offline);
    if (HasFatalFailure()) return;
    const auto models = snapshots_->items();
    ASSERT_EQ(models.size(), sessions.size());
    const Eigen::VectorXf& expected = offline.runner->model().params();
    const auto& pipeline = models.back().parameters();
    ASSERT_EQ(static_cast<Eigen::Index>(pipeline.size()), expected.size());
    for (Eigen::Index i = 0; i < expected.size(); ++i) {
      ASSERT_EQ(pipeline[static_cast<std::size_t>(i)], expected[i]) << "parameter " << i;
    }
    testing::expect_same_memory(offline.memory, buffer_->store());
  }

  testing::TempDir dir_;
  scene::Dataset dataset_;
  scene::LiveOptions live_;
  learn::StrategyConfig config_;
  robot_sim::RobotSimConfig robot_;
  scene::LiveRecorder recorder_;
  std::vector<scene::Household> sessions_;

  std::unique_ptr<dds::ServiceContext> probe_;
  std::optional<Collector<msg::ModelSnapshotPubSubType>> snapshots_;
  std::optional<Collector<msg::RejectPubSubType>> rejects_;
  std::optional<Collector<msg::RelocationPredictionPubSubType>> predictions_;
  std::optional<Collector<msg::DayScorePubSubType>> day_scores_;
  std::vector<std::unique_ptr<dds::ServiceContext>> contexts_;
  std::unique_ptr<services::BufferService> buffer_;
  std::unique_ptr<services::TrainService> train_;
  std::unique_ptr<services::PredictService> predict_;
  std::unique_ptr<services::GraphService> graph_;
  std::unique_ptr<services::IngestService> ingest_;
  std::unique_ptr<robot_sim::RobotSimulator> robot_sim_;
  // Last, so they stop before the services go.
  std::optional<testing::Background<services::BufferService>> buffer_thread_;
  std::optional<testing::Background<services::TrainService>> train_thread_;
  std::optional<testing::Background<services::PredictService>> predict_thread_;
  std::optional<testing::Background<services::GraphService>> graph_thread_;
  std::optional<testing::Background<services::IngestService>> ingest_thread_;
  std::optional<testing::Background<robot_sim::RobotSimulator>> robot_thread_;
};

TEST_F(LivePipelineTest, FiveServicesLearnTheLiveDaysAsTheOfflineCoreDoes) {
  plan(2, 4, 2, 2);
  if (HasFatalFailure()) return;
  // Two households of four days, two days a session: household0's two sessions, then its fifth
  // day (from 05:00 until the robot reports from household1 at its first time) closed by the
  // new context, then household1's two; household1's fifth day is open.
  ASSERT_EQ(sessions_.size(), 5U);
  EXPECT_EQ(sessions_[2].train.size(), 1U);
  EXPECT_TRUE(recorder_.rejects().empty());

  run_pipeline(kDomain, sessions_.size(), false);
  if (HasFatalFailure()) return;
  expect_offline_equality(sessions_);
}

TEST_F(LivePipelineTest, TheOnlineScoreOfAHabitualHouseholdRisesAsTheNightsTrain) {
  constexpr std::int32_t kDays = 12;
  constexpr std::int32_t kDaysPerSession = 3;
  plan(1, kDays, kDaysPerSession, 8);
  if (HasFatalFailure()) return;
  ASSERT_EQ(sessions_.size(), static_cast<std::size_t>(kDays / kDaysPerSession));

  run_pipeline(kCurveDomain, sessions_.size(), true);
  if (HasFatalFailure()) return;
  // Every closed day is scored (the open thirteenth is not), each by the model of the sessions
  // before it: ingest held the stream at every session's end until that model was out, and
  // predict adopts a model only for the session after those it learned from.
  ASSERT_TRUE(wait_until([&] { return day_scores_->size() >= kDays; }));
  std::vector<double> moved_correct(kDays, -1.0);
  for (const msg::DayScore& score : day_scores_->items()) {
    ASSERT_GE(score.day(), 0);
    ASSERT_LT(score.day(), kDays);
    EXPECT_EQ(score.model_version(), static_cast<std::uint32_t>(score.day() / kDaysPerSession))
        << "day " << score.day();
    const msg::OutcomeCounts& c = score.by_lookahead().at(0);  // 10 min
    eval::OutcomeCounts counts;
    counts.n_moved_correct = static_cast<std::int64_t>(c.n_moved_correct());
    counts.n_moved_wrong = static_cast<std::int64_t>(c.n_moved_wrong());
    counts.n_moved_missed = static_cast<std::int64_t>(c.n_moved_missed());
    moved_correct[static_cast<std::size_t>(score.day())] = counts.moved_correct_percent();
  }
  // The learning curve: the last session's days (mean Moved Correct) score best, 20 points and
  // more above the first's (measured: 0.0, 31.1, 22.9, 50.4 over the four sessions' days).
  std::vector<double> per_session(sessions_.size(), 0.0);
  for (std::int32_t day = 0; day < kDays; ++day) {
    ASSERT_GE(moved_correct[static_cast<std::size_t>(day)], 0.0) << "day " << day << " unscored";
    per_session[static_cast<std::size_t>(day / kDaysPerSession)] +=
        moved_correct[static_cast<std::size_t>(day)] / kDaysPerSession;
  }
  std::string curve;  // for the log and the test report
  for (const double mc : per_session)
    curve += fmt::format("{}{:.1f}", curve.empty() ? "" : " ", mc);
  ::testing::Test::RecordProperty("moved_correct_per_session", curve);
  std::printf("online Moved Correct per session's days: %s\n", curve.c_str());
  EXPECT_GT(per_session.back(), per_session.front() + 20.0) << curve;
  EXPECT_GT(per_session.back(), *std::max_element(per_session.begin(), per_session.end() - 1))
      << curve;
  expect_offline_equality(sessions_);
}

}  // namespace
}  // namespace streak
