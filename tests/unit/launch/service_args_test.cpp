// SPDX-License-Identifier: Apache-2.0
// What streak-launch tells its services: the learning flags reach buffer and train, the
// households reach ingest in session order, predict its state and score files, and numbers arrive
// exactly (lambda = 1e-7 and
// --realtime 1e-7, which std::to_string would send as 0.000000).
#include "service_args.hpp"

#include <algorithm>
#include <functional>
#include <optional>
#include <string>

#include <gtest/gtest.h>

#include "buffer_command_line.hpp"
#include "graph_command_line.hpp"
#include "ingest_command_line.hpp"
#include "predict_command_line.hpp"
#include "robot_command_line.hpp"
#include "train_command_line.hpp"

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

// argv parsed by the executable's own options, as its main does (the DDS flags the launcher adds
// to every service included); the error text, or "" when the parse and the config succeed.
template <class Line, class Config>
std::string parse_with(const ServiceCommand& command, void (*add_options)(CLI::App&, Line&),
                       Result<Config> (*config_of)(const Line&), Line& line,
                       std::optional<Config>& config) {
  CLI::App app{"test", "streak-" + command.name};
  add_options(app, line);
  std::vector<std::string> argv = command.args;
  for (const char* flag : {"--domain", "9", "--transport", "loopback", "--log-level", "warn"}) {
    argv.emplace_back(flag);
  }
  std::reverse(argv.begin(), argv.end());  // CLI11 takes a vector last argument first
  try {
    app.parse(argv);
  } catch (const CLI::ParseError& e) {
    return e.what();
  }
  auto made = config_of(line);
  if (!made) return made.error().message;
  config = *made;
  return "";
}

TEST(ServiceArgsTest, EveryExecutableParsesTheArgvTheLauncherGivesIt) {
  PipelineSettings s = settings();
  s.epochs = 7;
  s.live.on = true;
  s.live.ingest_state = "out/ingest-live.sqlite";
  s.live.factor = 20000;
  s.live.day_start = "06:30";
  for (const ServiceCommand& command : service_commands(s)) {
    SCOPED_TRACE(command.name);
    if (command.name == "buffer") {
      services::BufferCommandLine line;
      std::optional<services::BufferServiceConfig> config;
      ASSERT_EQ(
          parse_with(command, services::add_buffer_options, services::buffer_config, line, config),
          "");
      EXPECT_EQ(config->db_path, "buffer.db");
      EXPECT_EQ(config->buffer.beta, 5.0);  // the streak preset's
      EXPECT_EQ(line.overrides.lambda, 1e-7);
    } else if (command.name == "train") {
      services::TrainCommandLine line;
      std::optional<services::TrainServiceConfig> config;
      ASSERT_EQ(
          parse_with(command, services::add_train_options, services::train_config, line, config),
          "");
      EXPECT_EQ(config->training.n_epochs, 7);
      EXPECT_EQ(config->training.consolidation.lambda, 1e-7);
      EXPECT_EQ(config->checkpoint_dir, "checkpoints");
      EXPECT_EQ(line.common.dds.domain_id, 9);
    } else if (command.name == "predict") {
      services::PredictCommandLine line;
      std::optional<services::PredictConfig> config;
      ASSERT_EQ(parse_with(command, services::add_predict_options, services::predict_config, line,
                           config),
                "");
      EXPECT_EQ(config->state_path, "out/predict-state.json");
      EXPECT_EQ(config->scores_path, "out/predict-scores.db");
    } else if (command.name == "graph") {
      services::GraphCommandLine line;
      std::optional<services::GraphConfig> config;
      ASSERT_EQ(
          parse_with(command, services::add_graph_options, services::graph_config, line, config),
          "");
      EXPECT_EQ(config->exit_after_sessions, 0) << "live: the sessions are not known ahead";
    } else if (command.name == "ingest") {
      services::IngestCommandLine line;
      std::optional<services::IngestConfig> config;
      ASSERT_EQ(
          parse_with(command, services::add_ingest_options, services::ingest_config, line, config),
          "");
      EXPECT_TRUE(config->live);
      EXPECT_EQ(config->state_path, "out/ingest-live.sqlite");
      EXPECT_EQ(config->live_options.day_start_min, 6 * 60 + 30);
    } else if (command.name == "robot-sim") {
      robot_sim::RobotCommandLine line;
      std::optional<robot_sim::RobotSimConfig> config;
      ASSERT_EQ(
          parse_with(command, robot_sim::add_robot_options, robot_sim::robot_config, line, config),
          "");
      EXPECT_EQ(config->factor, 20000);
      EXPECT_EQ(config->households, (std::vector<std::string>{"h2", "h0"}));
      EXPECT_EQ(config->readers.n_readers, 1);
    } else {
      ADD_FAILURE() << "no parser for " << command.name;
    }
  }
}

TEST(ServiceArgsTest, TheDatasetRunsIngestAndGraphParseToo) {
  const auto commands = service_commands(settings());
  services::IngestCommandLine ingest;
  std::optional<services::IngestConfig> ingest_config;
  ASSERT_EQ(parse_with(command_of(commands, "ingest"), services::add_ingest_options,
                       services::ingest_config, ingest, ingest_config),
            "");
  EXPECT_EQ(ingest_config->households, (std::vector<std::string>{"h2", "h0"}));
  EXPECT_EQ(ingest_config->realtime_factor, 1e-7);
  EXPECT_TRUE(ingest_config->await_model);
  services::GraphCommandLine graph;
  std::optional<services::GraphConfig> graph_config;
  ASSERT_EQ(parse_with(command_of(commands, "graph"), services::add_graph_options,
                       services::graph_config, graph, graph_config),
            "");
  EXPECT_EQ(graph_config->exit_after_sessions, 2);
}

}  // namespace
}  // namespace streak::launch
