// SPDX-License-Identifier: Apache-2.0
// Test support only: the live days a simulated robot's run must become, made without DDS. The
// robot simulator's script of a dataset (every household's chosen days, then the closing clock
// ticks) goes through scene::LiveDays into a LiveRecorder, and the recorder's closed sessions
// become households of training days, the sessions the offline learning core must be fed to equal
// a live pipeline. Header-only; the test links streak_robot_sim.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "played_days.hpp"
#include "robot_script.hpp"
#include "robot_simulator.hpp"
#include "streak/dds/wire.hpp"
#include "streak/scene/dataset.hpp"
#include "streak/scene/live_days.hpp"
#include "streak/scene/live_recorder.hpp"

namespace streak::testing {

// What the robot of `robot` (its data_dir, days, calendar and clock period) plays, through
// LiveDays with `live` (ASSERTs that every step succeeds).
inline void record_live_days(const scene::Dataset& dataset, const scene::LiveOptions& live,
                             const robot_sim::RobotSimConfig& robot,
                             scene::LiveRecorder& recorder) {
  auto source = scene::DatasetSource::open(robot.data_dir);
  ASSERT_TRUE(source.ok()) << source.error().message;
  auto calendar = robot_sim::RobotCalendar::create(robot.start_date, robot.utc_offset_min);
  ASSERT_TRUE(calendar.ok());
  robot_sim::RobotScript script(*calendar, robot.clock_period_s);
  auto days = scene::LiveDays::create(
      dataset.vocabulary, [&](const std::string& name) { return source->household_nodes(name); },
      live, recorder);
  ASSERT_TRUE(days.ok());
  auto feed = [&](const std::vector<robot_sim::RobotEvent>& events) {
    for (const auto& event : events) {
      if (!event.observation) {
        ASSERT_TRUE((*days)->clock(event.stamp_s).ok());
        continue;
      }
      auto report = dds::from_msg(*event.observation);
      ASSERT_TRUE(report.ok());
      ASSERT_TRUE((*days)->offer(*report).ok());
    }
  };
  for (const auto& household : dataset.households) {
    auto logs = robot_sim::load_played_days(*source, household.name, robot.days, robot.max_days);
    ASSERT_TRUE(logs.ok()) << logs.error().message;
    for (const auto& log : *logs) {
      auto day = script.play(household.name, log);
      ASSERT_TRUE(day.ok()) << day.error().message;
      feed(day->events);
    }
  }
  feed(script.finish());
}

// The recorder's closed sessions as households of training days, in session order.
inline void closed_live_sessions(const scene::LiveRecorder& recorder, const scene::Dataset& dataset,
                                 std::vector<scene::Household>& out) {
  for (const auto& live_session : recorder.sessions()) {
    if (!live_session.closed) continue;
    scene::Household household;
    household.name = live_session.household;
    for (const auto& known : dataset.households) {
      if (known.name == household.name) household.nodes = known.nodes;
    }
    for (const auto& log : live_session.days) {
      auto day = scene::assemble_day(log, dataset.vocabulary, household.nodes);
      ASSERT_TRUE(day.ok()) << day.error().message;
      household.train.push_back(std::move(*day));
    }
    out.push_back(std::move(household));
  }
}

// The closed sessions of streak-launch --live --days-per-session 2 (its robot's settings, days
// cut at its default 05:00) on the dataset written to data_dir.
inline void launcher_live_sessions(const scene::Dataset& dataset,
                                   const std::filesystem::path& data_dir,
                                   std::vector<scene::Household>& out) {
  scene::LiveOptions live;
  live.day_start_min = 300.0;
  live.days_per_session = 2;
  robot_sim::RobotSimConfig robot;
  robot.data_dir = data_dir.string();
  scene::LiveRecorder recorder;
  record_live_days(dataset, live, robot, recorder);
  if (::testing::Test::HasFatalFailure()) return;
  closed_live_sessions(recorder, dataset, out);
}

}  // namespace streak::testing
