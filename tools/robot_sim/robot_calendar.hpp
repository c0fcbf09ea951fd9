// SPDX-License-Identifier: Apache-2.0
// The robot's calendar: day d of the played sequence is calendar day d after the start date, and a
// dataset time t (minutes since that day's midnight, past 1440 after midnight) happens at
// stamp_s = start + d * 86400 + t * 60 on the robot's clock (seconds since the Unix epoch, UTC).
// A UTC offset puts the days' midnights at local midnight.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "streak/core/result.hpp"

namespace streak::robot_sim {

class RobotCalendar {
 public:
  // start_date "YYYY-MM-DD" (local midnight of day 0); utc_offset_min in [-840, 840] (UTC-14 to
  // UTC+14). kConfig for anything else, naming the value.
  static Result<RobotCalendar> create(std::string_view start_date, std::int32_t utc_offset_min);

  // Robot clock of minute time_min of played day `day`.
  double stamp_s(std::int32_t day, double time_min) const;
  // "YYYY-MM-DD HH:MM:SS" of a stamp in the calendar's local time, for logs.
  std::string local_time(double stamp_s) const;

 private:
  RobotCalendar(std::int64_t start_s, std::int32_t utc_offset_min)
      : start_s_(start_s), utc_offset_min_(utc_offset_min) {}

  std::int64_t start_s_;  // Unix seconds of day 0's local midnight
  std::int32_t utc_offset_min_;
};

}  // namespace streak::robot_sim
