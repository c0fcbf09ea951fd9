// SPDX-License-Identifier: Apache-2.0
// Live mode's two clocks of robot time. LiveCalendar cuts the robot's timeline into days that
// begin at a configured local hour (04:00 by default), so an evening's activity past midnight
// stays with its day, as a dataset day's times run past 1440. ReorderWindow holds robot
// observations for a bounded time so that ones arriving out of order within the bound are
// released in stamp order; what is older than that is too late and is refused with the reason.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "streak/core/result.hpp"
#include "streak/scene/types.hpp"

namespace streak::scene {

inline constexpr double kMinutesPerDay = 1440.0;

// "HH:MM" (00:00 .. 23:59) as minutes since midnight; kConfig naming the text otherwise.
Result<double> parse_clock_time(const std::string& text);
// Minutes since midnight as "HH:MM" (the minute it falls in; hours past 24 stay as they are, a
// day's own clock).
std::string clock_time_text(double minutes);

// A moment of robot time on the live calendar.
struct LiveTime {
  std::int64_t day = 0;  // live days since the one that began on 1970-01-01 (local time)
  double time_min = 0;   // minutes since local midnight of that day's date, in [start, start+1440)
};

class LiveCalendar {
 public:
  // kConfig unless 0 <= day_start_min < 1440 and |utc_offset_min| <= 1440 (both finite).
  static Result<LiveCalendar> create(double day_start_min, double utc_offset_min);

  // stamp_s: seconds since 1970-01-01 00:00 UTC.
  LiveTime at(double stamp_s) const;
  double day_start_min() const { return day_start_min_; }
  // A live day's times lie in [day_start_min, day_end_min).
  double day_end_min() const { return day_start_min_ + kMinutesPerDay; }

 private:
  LiveCalendar(double day_start_min, double utc_offset_min)
      : day_start_min_(day_start_min), utc_offset_min_(utc_offset_min) {}
  double day_start_min_;
  double utc_offset_min_;
};

// An observation as a robot reports it: its household and robot-clock stamp, no day or split.
struct RobotReport {
  std::string household;
  double stamp_s = 0.0;  // seconds since 1970-01-01 00:00 UTC
  std::int32_t object_id = 0;
  Relation relation = Relation::kInside;
  std::int32_t location_id = 0;
};

class ReorderWindow {
 public:
  // kConfig unless bound_s >= 0 (finite).
  static Result<ReorderWindow> create(double bound_s);

  // Takes a report, or refuses it (kValidation, the reason only) when its stamp is not finite
  // or is before the watermark: it comes more than bound_s after robot time passed it.
  Status offer(const RobotReport& report);
  // Robot time reached stamp_s (a report's stamp or the robot's clock); never goes back.
  void reach(double stamp_s);
  // The held reports with stamp <= watermark(), in stamp order (arrival order among equal
  // stamps), no longer held.
  std::vector<RobotReport> release();
  // Newest robot time reached minus the bound (-inf before any).
  double watermark() const { return reached_s_ - bound_s_; }
  std::size_t n_held() const { return held_.size(); }

 private:
  explicit ReorderWindow(double bound_s) : bound_s_(bound_s) {}
  double bound_s_;
  double reached_s_;
  double released_to_s_;  // watermark at the last release: reports before it are too late
  std::multimap<double, RobotReport> held_;
};

}  // namespace streak::scene
