// SPDX-License-Identifier: Apache-2.0
// The live calendar and the reorder window (see live_clock.hpp).
#include "streak/scene/live_clock.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

#include <fmt/format.h>

namespace streak::scene {

Result<double> parse_clock_time(const std::string& text) {
  int hours = 0;
  int minutes = 0;
  char colon = 0;
  char rest = 0;
  if (std::sscanf(text.c_str(), "%2d%c%2d%c", &hours, &colon, &minutes, &rest) != 3 ||
      colon != ':' || hours < 0 || hours > 23 || minutes < 0 || minutes > 59) {
    return make_error(ErrorCode::kConfig, "time of day '{}' is not HH:MM (00:00 .. 23:59)", text);
  }
  return hours * 60.0 + minutes;
}

std::string clock_time_text(double minutes) {
  const auto whole = static_cast<long>(std::floor(minutes));
  return fmt::format("{:02d}:{:02d}", whole / 60, whole % 60);
}

Result<LiveCalendar> LiveCalendar::create(double day_start_min, double utc_offset_min) {
  if (!std::isfinite(day_start_min) || day_start_min < 0.0 || day_start_min >= kMinutesPerDay) {
    return make_error(ErrorCode::kConfig, "day start {} min must be in [0, 1440)", day_start_min);
  }
  if (!std::isfinite(utc_offset_min) || std::abs(utc_offset_min) > kMinutesPerDay) {
    return make_error(ErrorCode::kConfig, "UTC offset {} min must be within +-1440",
                      utc_offset_min);
  }
  return LiveCalendar(day_start_min, utc_offset_min);
}

LiveTime LiveCalendar::at(double stamp_s) const {
  const double local_min = stamp_s / 60.0 + utc_offset_min_;
  const double day = std::floor((local_min - day_start_min_) / kMinutesPerDay);
  return LiveTime{static_cast<std::int64_t>(day), local_min - day * kMinutesPerDay};
}

Result<ReorderWindow> ReorderWindow::create(double bound_s) {
  if (!std::isfinite(bound_s) || bound_s < 0.0) {
    return make_error(ErrorCode::kConfig, "reorder bound {} s must be >= 0", bound_s);
  }
  ReorderWindow window(bound_s);
  window.reached_s_ = -std::numeric_limits<double>::infinity();
  window.released_to_s_ = -std::numeric_limits<double>::infinity();
  return window;
}

Status ReorderWindow::offer(const RobotReport& report) {
  if (!std::isfinite(report.stamp_s)) {
    return make_error(ErrorCode::kValidation, "stamp {} is not a finite time", report.stamp_s);
  }
  if (report.stamp_s < released_to_s_) {
    return make_error(ErrorCode::kValidation,
                      "stamp {:.3f} s is {:.3f} s late: robot time had passed it by more than "
                      "the reorder bound of {} s",
                      report.stamp_s, released_to_s_ - report.stamp_s, bound_s_);
  }
  held_.emplace(report.stamp_s, report);  // after equal keys: arrival order is kept
  return ok_status();
}

void ReorderWindow::reach(double stamp_s) {
  if (std::isfinite(stamp_s) && stamp_s > reached_s_) reached_s_ = stamp_s;
}

std::vector<RobotReport> ReorderWindow::release() {
  const double mark = watermark();
  std::vector<RobotReport> out;
  auto end = held_.upper_bound(mark);
  for (auto it = held_.begin(); it != end; ++it) out.push_back(std::move(it->second));
  held_.erase(held_.begin(), end);
  if (mark > released_to_s_) released_to_s_ = mark;
  return out;
}

}  // namespace streak::scene
