// SPDX-License-Identifier: Apache-2.0
// What streak-launch tells its services: the learning flags reach buffer and train, the
// households reach ingest in session order, predict its state and score files, and numbers arrive
// exactly (lambda = 1e-7 and
// --realtime 1e-7, which std::to_string would send as 0.000000).
#include "service_args.hpp"

#include <algorithm>
#include <string>

#include <gtest/gtest.h>

namespace streak::launch {
namespace {

PipelineSettings settings() {
  PipelineSettings s;
  s.data_dir = "data";
  s.db_path = "buffer.db";
  s.checkpoint_dir = "checkpoints";
  s.predict_state = "out/predict-state.json";
  s.predict_scores = "out/predict-scores.db";
  s.households = {"h2", "h0"};
  s.learning.lambda = 1e-7;
  s.realtime = 1e-7;
  return s;
}

const ServiceCommand& command_of(const std::vector<ServiceCommand>& commands,
                                 const std::string& name) {
  const auto found = std::find_if(commands.begin(), commands.end(),
                                  [&](const ServiceCommand& c) { return c.name == name; });
  static const ServiceCommand none;
  EXPECT_NE(found, commands.end()) << name;
  return found == commands.end() ? none : *found;
}

// The value after the first `flag`, or "" if there is none.
std::string value_of(const ServiceCommand& command, const std::string& flag) {
  const auto found = std::find(command.args.begin(), command.args.end(), flag);
  return found == command.args.end() || found + 1 == command.args.end() ? "" : *(found + 1);
}

TEST(ServiceArgsTest, StartsTheFiveServicesWithTheStreamLast) {
  std::vector<std::string> names;
  for (const ServiceCommand& command : service_commands(settings())) names.push_back(command.name);
  EXPECT_EQ(names, (std::vector<std::string>{"buffer", "train", "predict", "graph", "ingest"}));
}

TEST(ServiceArgsTest, ASmallLambdaReachesBufferAndTrainExactly) {
  const auto commands = service_commands(settings());
  for (const char* name : {"buffer", "train"}) {
    const std::string lambda = value_of(command_of(commands, name), "--lambda");
    ASSERT_FALSE(lambda.empty()) << name;
    EXPECT_EQ(std::stod(lambda), 1e-7) << name << ": " << lambda;
  }
}

TEST(ServiceArgsTest, ASlowPaceReachesIngestExactly) {
  const std::string realtime =
      value_of(command_of(service_commands(settings()), "ingest"), "--realtime");
  ASSERT_FALSE(realtime.empty());
  EXPECT_EQ(std::stod(realtime), 1e-7) << realtime;
}

TEST(ServiceArgsTest, IngestStreamsTheHouseholdsInSessionOrderAndGraphCountsThem) {
  const auto commands = service_commands(settings());
  const auto& ingest = command_of(commands, "ingest").args;
  const auto first = std::find(ingest.begin(), ingest.end(), "--households");
  ASSERT_NE(first, ingest.end());
  EXPECT_EQ(std::vector<std::string>(first, ingest.end()),
            (std::vector<std::string>{"--households", "h2", "--households", "h0"}));
  EXPECT_EQ(value_of(command_of(commands, "graph"), "--exit-after-sessions"), "2");
}

TEST(ServiceArgsTest, PredictKeepsItsStateAndItsScores) {
  const auto commands = service_commands(settings());
  const auto& predict = command_of(commands, "predict");
  EXPECT_EQ(value_of(predict, "--state"), "out/predict-state.json");
  EXPECT_EQ(value_of(predict, "--scores"), "out/predict-scores.db");
}

TEST(ServiceArgsTest, LiveModeAddsTheRobotAndHandsIngestItsSchedule) {
  PipelineSettings s = settings();
  s.live.on = true;
  s.live.days_per_session = 3;
  s.live.ingest_state = "out/ingest-live.sqlite";
  const auto plain = service_commands(s);
  std::vector<std::string> names;
  for (const ServiceCommand& command : plain) names.push_back(command.name);
  EXPECT_EQ(names, (std::vector<std::string>{"buffer", "train", "predict", "graph", "ingest",
                                             "robot-sim"}));
  const auto& ingest = command_of(plain, "ingest").args;
  EXPECT_EQ(value_of(command_of(plain, "ingest"), "--days-per-session"), "3");
  EXPECT_EQ(value_of(command_of(plain, "ingest"), "--state"), "out/ingest-live.sqlite");
  EXPECT_EQ(std::count(ingest.begin(), ingest.end(), "--await-model"), 0);
  const auto& predict = command_of(plain, "predict").args;
  EXPECT_EQ(std::count(predict.begin(), predict.end(), "--await-model"), 0);
  s.live.await_model = true;
  const auto awaited = service_commands(s);
  for (const char* name : {"ingest", "predict"}) {
    const auto& awaiting = command_of(awaited, name).args;
    EXPECT_EQ(std::count(awaiting.begin(), awaiting.end(), "--await-model"), 1) << name;
  }
}

TEST(ServiceArgsTest, AnUnsetLearningFlagLeavesThePresetsValue) {
  PipelineSettings s = settings();
  s.learning = {};
  for (const ServiceCommand& command : service_commands(s)) {
    EXPECT_EQ(value_of(command, "--lambda"), "") << command.name;
  }
}

}  // namespace
}  // namespace streak::launch
