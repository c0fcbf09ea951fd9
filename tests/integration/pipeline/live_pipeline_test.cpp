// SPDX-License-Identifier: Apache-2.0
// Live mode through the five services in one test process (each on its own participant, over
// loopback on a private domain): streak-robot-sim plays two synthetic households as a robot
// would (what it sees change, stamped by its clock, and the clock), ingest cuts the days at
// 05:00 and closes a learning session every two days or at a new household. The memory and the
// weights after every session must equal, bit for bit, those of the offline learning core fed
// the same live days (the robot's script through LiveDays, the scene library's samples).
#include "buffer_service.hpp"
#include "dds_test_support.hpp"
#include "graph_service.hpp"
#include "ingest_service.hpp"
#include "offline_learning.hpp"
#include "played_days.hpp"
#include "predict_service.hpp"
#include "robot_script.hpp"
#include "robot_simulator.hpp"
#include "streak/dds/wire.hpp"
#include "streak/scene/dataset.hpp"
#include "streak/scene/live_recorder.hpp"
#include "synthetic_fixture.hpp"
#include "train_service.hpp"

namespace streak {
namespace {

using testing::Collector;
using testing::wait_until;

constexpr int kDomain = 165;

class LivePipelineTest : public ::testing::Test {
 protected:
  void SetUp() override {
    auto dataset = testing::write_synthetic(dir_.path() / "data", 2, 4, 0);
    ASSERT_TRUE(dataset.ok()) << dataset.error().message;
    dataset_ = std::move(*dataset);
    live_.day_start_min = 300.0;
    live_.days_per_session = 2;
    config_ = *learn::strategy_preset("streak");
    config_.n_epochs = 2;
    config_.seed = 3;
    robot_.data_dir = data();
    robot_.days = robot_sim::DaySelection::kTrain;
  }
  std::string data() const { return (dir_.path() / "data").string(); }

  // The robot's script of the whole run, through LiveDays: the live days the pipeline must see.
  void record_offline(scene::LiveRecorder& recorder) {
    auto source = scene::DatasetSource::open(data());
    ASSERT_TRUE(source.ok());
    auto calendar = robot_sim::RobotCalendar::create(robot_.start_date, robot_.utc_offset_min);
    ASSERT_TRUE(calendar.ok());
    robot_sim::RobotScript script(*calendar, robot_.clock_period_s);
    auto live = scene::LiveDays::create(
        dataset_.vocabulary, [&](const std::string& name) { return source->household_nodes(name); },
        live_, recorder);
    ASSERT_TRUE(live.ok());
    auto feed = [&](const std::vector<robot_sim::RobotEvent>& events) {
      for (const auto& event : events) {
        if (!event.observation) {
          ASSERT_TRUE((*live)->clock(event.stamp_s).ok());
          continue;
        }
        auto report = dds::from_msg(*event.observation);
        ASSERT_TRUE(report.ok());
        ASSERT_TRUE((*live)->offer(*report).ok());
      }
    };
    for (const auto& household : dataset_.households) {
      auto days = robot_sim::load_played_days(*source, household.name, robot_.days, 0);
      ASSERT_TRUE(days.ok()) << days.error().message;
      for (const auto& log : *days) {
        auto day = script.play(household.name, log);
        ASSERT_TRUE(day.ok()) << day.error().message;
        feed(day->events);
      }
    }
    feed(script.finish());
  }

  testing::TempDir dir_;
  scene::Dataset dataset_;
  scene::LiveOptions live_;
  learn::StrategyConfig config_;
  robot_sim::RobotSimConfig robot_;
};

TEST_F(LivePipelineTest, FiveServicesLearnTheLiveDaysAsTheOfflineCoreDoes) {
  scene::LiveRecorder recorder;
  record_offline(recorder);
  if (HasFatalFailure()) return;
  // Two households of four days, two days a session: household0's two sessions, then its fifth
  // day (from 05:00 until the robot reports from household1 at its first time) closed by the
  // new context, then household1's two; household1's fifth day is open.
  std::vector<scene::Household> sessions;
  for (const auto& live_session : recorder.sessions()) {
    if (!live_session.closed) continue;
    scene::Household household;
    household.name = live_session.household;
    household.nodes = dataset_.households[household.name == "household0" ? 0 : 1].nodes;
    for (const auto& log : live_session.days) {
      auto day = scene::assemble_day(log, dataset_.vocabulary, household.nodes);
      ASSERT_TRUE(day.ok()) << day.error().message;
      household.train.push_back(std::move(*day));
    }
    sessions.push_back(std::move(household));
  }
  ASSERT_EQ(sessions.size(), 5U);
  EXPECT_EQ(sessions[2].train.size(), 1U);
  EXPECT_TRUE(recorder.rejects().empty());

  auto probe = testing::loopback_context(kDomain, "echo");
  ASSERT_TRUE(probe);
  Collector<msg::ModelSnapshotPubSubType> snapshots(*probe, dds::topics::kModelSnapshots);
  Collector<msg::RejectPubSubType> rejects(*probe, dds::topics::kRejects);
  Collector<msg::RelocationPredictionPubSubType> predictions(*probe, dds::topics::kPredictions);
  std::vector<std::unique_ptr<dds::ServiceContext>> contexts;
  auto context = [&](const char* name) -> dds::ServiceContext& {
    contexts.push_back(testing::loopback_context(kDomain, name));
    return *contexts.back();
  };
  services::BufferServiceConfig buffer_config;
  buffer_config.data_dir = data();
  buffer_config.db_path = (dir_.path() / "buffer.db").string();
  buffer_config.strategy = config_.strategy;
  buffer_config.buffer = config_.buffer;
  buffer_config.seed = config_.seed;
  auto buffer = services::BufferService::create(context("buffer"), buffer_config);
  ASSERT_TRUE(buffer.ok()) << buffer.error().message;
  services::TrainServiceConfig train_config;
  train_config.data_dir = data();
  train_config.checkpoint_dir = dir_.path() / "checkpoints";
  train_config.training = config_;
  auto train = services::TrainService::create(context("train"), train_config);
  ASSERT_TRUE(train.ok()) << train.error().message;
  services::PredictConfig predict_config;
  predict_config.data_dir = data();
  auto predict = services::PredictService::create(context("predict"), predict_config);
  ASSERT_TRUE(predict.ok()) << predict.error().message;
  services::GraphConfig graph_config;
  graph_config.data_dir = data();
  graph_config.state_readers.n_readers = 1;  // the predictor
  auto graph = services::GraphService::create(context("graph"), graph_config);
  ASSERT_TRUE(graph.ok()) << graph.error().message;
  services::IngestConfig ingest_config;
  ingest_config.data_dir = data();
  ingest_config.live = true;
  ingest_config.live_options = live_;
  ingest_config.state_path = (dir_.path() / "ingest.sqlite").string();
  auto ingest = services::IngestService::create(context("ingest"), ingest_config);
  ASSERT_TRUE(ingest.ok()) << ingest.error().message;
  auto robot = robot_sim::RobotSimulator::create(context("robot"), robot_);
  ASSERT_TRUE(robot.ok()) << robot.error().message;

  testing::Background buffer_thread(**buffer);
  testing::Background train_thread(**train);
  testing::Background predict_thread(**predict);
  testing::Background graph_thread(**graph);
  testing::Background ingest_thread(**ingest);
  ASSERT_TRUE(wait_until([&] {
    return (*graph)->n_observation_writers() > 0 && (*predict)->n_state_writers() > 0 &&
           (*predict)->n_prediction_readers() > 0;
  }));
  testing::Background robot_thread(**robot);
  ASSERT_TRUE(wait_until([&] { return robot_thread.finished(); }, std::chrono::seconds(120)));
  ASSERT_TRUE(robot_thread.ok());
  ASSERT_TRUE(wait_until([&] { return snapshots.size() >= 5; }, std::chrono::seconds(120)));
  ASSERT_TRUE(wait_until([&] {
    auto log = (*buffer)->store().memory_log();
    return log.ok() && !log->empty() && log->back().after_session == 4;
  }));
  EXPECT_EQ(rejects.size(), 0U);
  EXPECT_GT(predictions.size(), 0U);

  // The offline core on the same live days, seed and settings.
  testing::OfflineLearning offline;
  offline.runner = std::make_unique<learn::StrategyRunner>(learn::model_mask(dataset_.vocabulary),
                                                           config_, offline.memory);
  std::vector<std::vector<learn::SessionSample>> samples;
  for (std::size_t k = 0; k < sessions.size(); ++k) {
    samples.push_back(learn::session_samples(sessions[k], static_cast<std::int32_t>(k)));
    ASSERT_TRUE(offline.runner->run_session(samples).ok()) << "session " << k;
  }
  const auto models = snapshots.items();
  ASSERT_EQ(models.size(), 5U);
  const Eigen::VectorXf& expected = offline.runner->model().params();
  const auto& pipeline = models.back().parameters();
  ASSERT_EQ(static_cast<Eigen::Index>(pipeline.size()), expected.size());
  for (Eigen::Index i = 0; i < expected.size(); ++i) {
    ASSERT_EQ(pipeline[static_cast<std::size_t>(i)], expected[i]) << "parameter " << i;
  }
  testing::expect_same_memory(offline.memory, (*buffer)->store());
}

}  // namespace
}  // namespace streak
