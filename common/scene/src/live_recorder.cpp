// SPDX-License-Identifier: Apache-2.0
// Live sessions kept as day logs (see live_recorder.hpp).
#include "streak/scene/live_recorder.hpp"

#include <fmt/format.h>

namespace streak::scene {

Status LiveRecorder::begin_session(const std::string& household, std::int32_t /*planned_days*/) {
  sessions_.push_back(LiveSession{household, {}, false});
  return ok_status();
}

Status LiveRecorder::begin_day(std::int32_t day, double first_time_min) {
  if (sessions_.empty() || sessions_.back().closed || day_open_) {
    return make_error(ErrorCode::kState, "day {} begins outside an open session or in a day", day);
  }
  DayLog log;
  log.split = Split::kTrain;
  log.index = day;
  log.first_time_min = first_time_min;
  log.last_time_min = first_time_min;
  log.source = fmt::format("{} live day {}", sessions_.back().household, day);
  sessions_.back().days.push_back(std::move(log));
  day_open_ = true;
  return ok_status();
}

Result<DayLog*> LiveRecorder::open_day(const char* call) {
  if (!day_open_) return make_error(ErrorCode::kState, "{} outside a day", call);
  return &sessions_.back().days.back();
}

Status LiveRecorder::row(const Observation& row) {
  auto day = open_day("row");
  if (!day) return day.error();
  (*day)->observations.push_back(row);
  (*day)->origins.push_back(static_cast<std::int32_t>((*day)->observations.size()));
  return ok_status();
}

Status LiveRecorder::advance(double /*time_min*/) {
  if (auto day = open_day("advance"); !day) return day.error();
  return ok_status();
}

Status LiveRecorder::end_day(double last_time_min) {
  auto day = open_day("end_day");
  if (!day) return day.error();
  (*day)->last_time_min = last_time_min;
  day_open_ = false;
  return ok_status();
}

Status LiveRecorder::end_session(std::int32_t /*n_days*/) {
  if (sessions_.empty() || day_open_) {
    return make_error(ErrorCode::kState, "session ends without one open or inside a day");
  }
  sessions_.back().closed = true;
  return ok_status();
}

void LiveRecorder::reject(const std::string& source, const std::string& reason) {
  rejects_.push_back(source + ": " + reason);
}

}  // namespace streak::scene
