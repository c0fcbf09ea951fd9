// SPDX-License-Identifier: Apache-2.0
// The command lines streak-launch starts its five services with, built in one place so that what
// a service is told can be tested without starting it. Numbers go over in their shortest exact
// form (learn::exact_flag_value): lambda = 1e-7 or --realtime 1e-7 must arrive as given, which
// std::to_string ("0.000000") does not do.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "streak/learn/learner.hpp"
#include "streak/learn/seed.hpp"
#include "streak/learn/strategy_options.hpp"
#include "streak/scene/live_clock.hpp"
#include "streak/scene/live_days.hpp"

namespace streak::launch {

// What the launcher hands on to its services.
struct PipelineSettings {
  std::string data_dir;
  std::string db_path;
  std::string checkpoint_dir;
  std::string graph_state;              // the graph service's checkpoint log
  std::string predict_state;            // the predictor's answered-tick marks
  std::string predict_scores;           // the predictor's online scores (SQLite)
  std::vector<std::string> households;  // session order
  std::string strategy = "streak";
  int epochs = learn::kDefaultEpochs;
  std::uint64_t seed = learn::kDefaultSeed;
  learn::StrategyOverrides learning;  // handed on to buffer and train as given
  double realtime = 0.0;              // ingest pace: 0 full speed, F x real time
  // Live mode: streak-robot-sim plays the households as a robot; ingest makes days and sessions.
  struct Live {
    bool on = false;
    std::string ingest_state;  // the robot's input log (SQLite)
    std::string day_start = scene::clock_time_text(scene::LiveOptions{}.day_start_min);
    int days_per_session = 1;
    std::string days = "all";  // the robot plays train, test or all days of each household
    int max_days = 0;          // per household (0: all)
    double factor = 0.0;       // the robot's pace, F x real time
    bool await_model = false;  // ingest holds the stream at a session's end until its model
  } live;
};

struct ServiceCommand {
  std::string name;               // "buffer", ..., the executable streak-<name>
  std::vector<std::string> args;  // without the DDS flags every service takes
};

// The five services in start order: buffer, train, predict, graph, ingest (the stream last); in
// live mode the robot (streak-robot-sim, identity "robot") after them.
std::vector<ServiceCommand> service_commands(const PipelineSettings& settings);

}  // namespace streak::launch
