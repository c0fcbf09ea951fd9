// SPDX-License-Identifier: Apache-2.0
// streak-robot-sim's command line, in its library so that a test parses the launcher's argv with
// it: every RobotSimConfig field and the DDS options every executable takes.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "robot_simulator.hpp"
#include "streak/dds/service_main.hpp"

namespace streak::robot_sim {

struct RobotCommandLine {
  dds::CommonOptions common;
  RobotSimConfig config;
  std::string form = "auto";
  std::string days = "all";
};

// Adds every option to app, writing into line (which must outlive the parse).
void add_robot_options(CLI::App& app, RobotCommandLine& line);
// The simulator's config after the parse; kConfig when the options do not make one.
Result<RobotSimConfig> robot_config(const RobotCommandLine& line);

}  // namespace streak::robot_sim
