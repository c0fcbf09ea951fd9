// SPDX-License-Identifier: Apache-2.0
// RobotScript: what a robot walking through a household would publish, day by day, without DDS.
// It keeps the robot's belief (where it last saw each object) and reports only what changed: on
// a household's first day every object's place at the day's first time (a full survey), on later
// days at the first time only the objects the day's snapshot has elsewhere, then every row whose
// place (relation and location) differs from the belief, at its time. An unchanged placement is
// never reported again. Between and right before observations it ticks the robot's clock every
// clock period (at whole multiples of it since the epoch), so a consumer can close days and
// advance grid ticks while nothing is seen; clock and observations never go back in time.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include <streak/msg/observation.h>

#include "robot_calendar.hpp"
#include "streak/core/result.hpp"
#include "streak/scene/day_log.hpp"

namespace streak::robot_sim {

// One thing the robot publishes at stamp_s: an observation, or (empty) a RobotClock tick.
struct RobotEvent {
  double stamp_s = 0.0;
  std::optional<msg::RobotObservation> observation;
};

// One played day: its events from the first clock tick after the previous day to its end.
struct RobotDay {
  std::string household;
  scene::Split split = scene::Split::kTrain;
  std::int32_t index = 0;               // day number within the split
  std::int32_t calendar_day = 0;        // day of the played sequence
  double first_stamp_s = 0.0;           // the day's first time
  double end_stamp_s = 0.0;             // the day's last state time
  std::int32_t n_snapshot_reports = 0;  // at the first time: the survey, or what changed overnight
  std::int32_t n_move_reports = 0;      // later rows that changed the robot's belief
  std::int32_t n_clock_ticks = 0;
  std::vector<RobotEvent> events;  // in stamp order

  std::int32_t n_observations() const { return n_snapshot_reports + n_move_reports; }
};

class RobotScript {
 public:
  // clock_period_s > 0 (checked).
  RobotScript(const RobotCalendar& calendar, double clock_period_s);

  // Plays `log` as the next calendar day. A household other than the previous day's starts with
  // an empty belief, so its first day is a full survey. The rows must be a valid day (sorted by
  // time, as scene::assemble_day checks); kValidation if the day would begin on the robot's clock
  // before the previous day ended (it runs past the next day's first time), naming both days.
  Result<RobotDay> play(const std::string& household, const scene::DayLog& log);

  // The clock ticks after the last day up to when the next day would begin (the last day's first
  // time one day later, or its end if that is later), so a consumer can close the last day.
  std::vector<RobotEvent> finish();

  std::int32_t n_days() const { return n_days_; }

 private:
  struct Place {
    scene::Relation relation = scene::Relation::kInside;
    std::int32_t location_id = 0;
    bool operator==(const Place&) const = default;
  };

  // Whether the robot sees `row` as news, updating its belief if so.
  bool changes_belief(const scene::Observation& row);
  // Appends the clock ticks due up to stamp_s: each period multiple after the last tick, then
  // stamp_s itself (once).
  std::int32_t tick_to(double stamp_s, std::vector<RobotEvent>& events);

  RobotCalendar calendar_;
  double clock_period_s_;
  std::int32_t n_days_ = 0;
  std::string household_;  // of the previous day
  std::unordered_map<std::int32_t, Place> belief_;
  std::optional<double> last_tick_s_;
  std::string previous_day_;  // "household0 train day 3", for the error of an overlap
  double previous_end_s_ = 0.0;
  double next_day_begin_s_ = 0.0;  // where finish() runs the clock to
};

}  // namespace streak::robot_sim
