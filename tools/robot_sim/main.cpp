// SPDX-License-Identifier: Apache-2.0
// streak-robot-sim: plays dataset households onto streak/observations/raw and streak/clock as a
// robot would (see robot_simulator.hpp).
#include "robot_command_line.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "Plays households of a dataset as a robot's observations (only what changed, "
      "stamped by a robot clock) onto streak/observations/raw, ticking streak/clock.",
      "streak-robot-sim"};
  streak::robot_sim::RobotCommandLine line;
  streak::robot_sim::add_robot_options(app, line);
  return streak::dds::run_main(app, argc, argv, [&]() -> streak::Status {
    auto config = streak::robot_sim::robot_config(line);
    if (!config) return config.error();
    return streak::dds::run_service<streak::robot_sim::RobotSimulator>(line.common, *config);
  });
}
