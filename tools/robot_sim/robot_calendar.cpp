// SPDX-License-Identifier: Apache-2.0
// Dates to robot clock stamps and back, with std::chrono's civil calendar.
#include "robot_calendar.hpp"

#include <charconv>
#include <chrono>
#include <cmath>

namespace streak::robot_sim {
namespace {

namespace chrono = std::chrono;

constexpr std::int32_t kMaxUtcOffsetMin = 14 * 60;
constexpr double kSecondsPerDay = 86400.0;

// The number in text[begin, begin + n), or -1 if those are not n digits.
int digits_at(std::string_view text, std::size_t begin, std::size_t n) {
  int value = -1;
  const char* first = text.data() + begin;
  const auto [end, error] = std::from_chars(first, first + n, value);
  return error == std::errc() && end == first + n ? value : -1;
}

}  // namespace

Result<RobotCalendar> RobotCalendar::create(std::string_view start_date,
                                            std::int32_t utc_offset_min) {
  const bool shaped = start_date.size() == 10 && start_date[4] == '-' && start_date[7] == '-';
  const int year = shaped ? digits_at(start_date, 0, 4) : -1;
  const int month = shaped ? digits_at(start_date, 5, 2) : -1;
  const int day = shaped ? digits_at(start_date, 8, 2) : -1;
  const bool in_range = year >= 1970 && month >= 1 && month <= 12 && day >= 1 && day <= 31;
  const chrono::year_month_day date{chrono::year(year),
                                    chrono::month(static_cast<unsigned>(in_range ? month : 1)),
                                    chrono::day(static_cast<unsigned>(in_range ? day : 1))};
  if (!in_range || !date.ok()) {
    return make_error(ErrorCode::kConfig, "--start '{}' is not a date YYYY-MM-DD from 1970 on",
                      start_date);
  }
  if (utc_offset_min < -kMaxUtcOffsetMin || utc_offset_min > kMaxUtcOffsetMin) {
    return make_error(ErrorCode::kConfig, "--utc-offset {} min outside [-{}, {}]", utc_offset_min,
                      kMaxUtcOffsetMin, kMaxUtcOffsetMin);
  }
  const std::int64_t midnight_utc_s =
      chrono::duration_cast<chrono::seconds>(chrono::sys_days(date).time_since_epoch()).count();
  return RobotCalendar(midnight_utc_s - std::int64_t{utc_offset_min} * 60, utc_offset_min);
}

double RobotCalendar::stamp_s(std::int32_t day, double time_min) const {
  return static_cast<double>(start_s_) + day * kSecondsPerDay + time_min * 60.0;
}

std::string RobotCalendar::local_time(double stamp_s) const {
  const chrono::sys_seconds local{
      chrono::seconds(static_cast<std::int64_t>(std::floor(stamp_s)) + utc_offset_min_ * 60)};
  const chrono::sys_days day = chrono::floor<chrono::days>(local);
  const chrono::year_month_day date{day};
  const chrono::hh_mm_ss time{local - day};
  return fmt::format("{:04}-{:02}-{:02} {:02}:{:02}:{:02}", static_cast<int>(date.year()),
                     static_cast<unsigned>(date.month()), static_cast<unsigned>(date.day()),
                     time.hours().count(), time.minutes().count(), time.seconds().count());
}

}  // namespace streak::robot_sim
