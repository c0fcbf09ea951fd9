// SPDX-License-Identifier: Apache-2.0
// What the robot simulator plays from a dataset, without DDS: every played day's log and
// RobotScript output, household after household, plus the closing clock ticks. The robot
// simulator's unit tests check it against the dataset; its integration test against what a reader
// receives.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "played_days.hpp"
#include "robot_script.hpp"

namespace streak::testing {

struct RobotRun {
  std::vector<std::string> households;         // of each played day
  std::vector<scene::DayLog> logs;             // each played day's rows
  std::vector<robot_sim::RobotDay> days;       // what the robot published on it
  std::vector<robot_sim::RobotEvent> closing;  // RobotScript::finish()

  // Every event in publishing order.
  std::vector<robot_sim::RobotEvent> events() const {
    std::vector<robot_sim::RobotEvent> all;
    for (const robot_sim::RobotDay& day : days) {
      all.insert(all.end(), day.events.begin(), day.events.end());
    }
    all.insert(all.end(), closing.begin(), closing.end());
    return all;
  }
};

inline RobotRun play_robot_run(const std::filesystem::path& dir,
                               const std::vector<std::string>& households,
                               robot_sim::DaySelection selection, std::int32_t max_days,
                               const robot_sim::RobotCalendar& calendar, double clock_period_s) {
  RobotRun run;
  auto source = scene::DatasetSource::open(dir);
  EXPECT_TRUE(source.ok()) << source.error().message;
  if (!source) return run;
  robot_sim::RobotScript script(calendar, clock_period_s);
  for (const std::string& household : households) {
    auto logs = robot_sim::load_played_days(*source, household, selection, max_days);
    EXPECT_TRUE(logs.ok()) << logs.error().message;
    if (!logs) return run;
    for (scene::DayLog& log : *logs) {
      auto day = script.play(household, log);
      EXPECT_TRUE(day.ok()) << day.error().message;
      if (!day) return run;
      run.households.push_back(household);
      run.logs.push_back(std::move(log));
      run.days.push_back(std::move(*day));
    }
  }
  run.closing = script.finish();
  return run;
}

}  // namespace streak::testing
