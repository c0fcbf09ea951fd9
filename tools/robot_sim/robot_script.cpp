// SPDX-License-Identifier: Apache-2.0
// The robot's belief and clock over the played days (see robot_script.hpp).
#include "robot_script.hpp"

#include <algorithm>
#include <cmath>

#include "streak/core/check.hpp"
#include "streak/dds/wire.hpp"
#include "streak/scene/event_log.hpp"

namespace streak::robot_sim {

RobotScript::RobotScript(const RobotCalendar& calendar, double clock_period_s)
    : calendar_(calendar), clock_period_s_(clock_period_s) {
  STREAK_CHECK(clock_period_s > 0.0, "the clock period must be positive");
}

Result<RobotDay> RobotScript::play(const std::string& household, const scene::DayLog& log) {
  RobotDay day;
  day.household = household;
  day.split = log.split;
  day.index = log.index;
  day.calendar_day = n_days_;
  day.first_stamp_s = calendar_.stamp_s(n_days_, log.first_time_min);
  day.end_stamp_s = calendar_.stamp_s(n_days_, log.last_time_min);
  std::string label =
      fmt::format("{} {} day {}", household, scene::split_name(log.split), log.index);
  if (n_days_ > 0 && day.first_stamp_s < previous_end_s_) {
    return make_error(ErrorCode::kValidation,
                      "{} ({}) begins on robot day {} at {}, before {} ended at {}", label,
                      log.source, n_days_, calendar_.local_time(day.first_stamp_s), previous_day_,
                      calendar_.local_time(previous_end_s_));
  }
  if (household != household_) {
    belief_.clear();
    household_ = household;
  }
  for (const scene::Observation& row : log.observations) {
    if (!changes_belief(row)) continue;
    ++(row.time_min == log.first_time_min ? day.n_snapshot_reports : day.n_move_reports);
    const double stamp_s = calendar_.stamp_s(n_days_, row.time_min);
    day.n_clock_ticks += tick_to(stamp_s, day.events);
    STREAK_CHECK(*last_tick_s_ == stamp_s, "rows out of time order (assemble_day refuses them)");
    msg::RobotObservation observation;
    observation.household(household);
    observation.stamp_s(stamp_s);
    observation.object_id(row.object_id);
    observation.relation(dds::to_msg(row.relation));
    observation.location_id(row.location_id);
    day.events.push_back({stamp_s, std::move(observation)});
  }
  day.n_clock_ticks += tick_to(day.end_stamp_s, day.events);
  previous_day_ = std::move(label);
  previous_end_s_ = day.end_stamp_s;
  next_day_begin_s_ = std::max(day.end_stamp_s, calendar_.stamp_s(n_days_ + 1, log.first_time_min));
  ++n_days_;
  return day;
}

std::vector<RobotEvent> RobotScript::finish() {
  std::vector<RobotEvent> events;
  if (n_days_ > 0) tick_to(next_day_begin_s_, events);
  return events;
}

bool RobotScript::changes_belief(const scene::Observation& row) {
  const Place seen{row.relation, row.location_id};
  const auto [believed, is_new] = belief_.try_emplace(row.object_id, seen);
  if (is_new) return true;
  if (believed->second == seen) return false;
  believed->second = seen;
  return true;
}

std::int32_t RobotScript::tick_to(double stamp_s, std::vector<RobotEvent>& events) {
  if (last_tick_s_ && stamp_s <= *last_tick_s_) return 0;
  std::int32_t n_ticks = 0;
  if (last_tick_s_) {
    for (auto k = static_cast<std::int64_t>(std::floor(*last_tick_s_ / clock_period_s_)) + 1;
         static_cast<double>(k) * clock_period_s_ < stamp_s; ++k) {
      const double tick_s = static_cast<double>(k) * clock_period_s_;
      if (tick_s <= *last_tick_s_) continue;  // rounding at a multiple
      events.push_back({tick_s, std::nullopt});
      ++n_ticks;
    }
  }
  events.push_back({stamp_s, std::nullopt});
  last_tick_s_ = stamp_s;
  return n_ticks + 1;
}

}  // namespace streak::robot_sim
