// SPDX-License-Identifier: Apache-2.0
// The robot simulator's DDS side: pacing and writing what RobotScript plays.
#include "robot_simulator.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

#include <fmt/ranges.h>
#include <spdlog/spdlog.h>

namespace streak::robot_sim {
namespace {

double wall_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

Status check_config(const RobotSimConfig& config, const scene::DatasetSource& source) {
  if (!(config.factor >= 0.0) || !std::isfinite(config.factor)) {
    return make_error(ErrorCode::kConfig, "--realtime {} must be >= 0", config.factor);
  }
  if (!(config.clock_period_s > 0.0) || !std::isfinite(config.clock_period_s)) {
    return make_error(ErrorCode::kConfig, "--clock-period {} s must be positive",
                      config.clock_period_s);
  }
  if (config.max_days < 0) {
    return make_error(ErrorCode::kConfig, "--max-days {} must be >= 0", config.max_days);
  }
  const auto& known = source.household_names();
  for (const std::string& household : config.households) {
    if (std::find(known.begin(), known.end(), household) == known.end()) {
      return make_error(ErrorCode::kConfig, "{} is not a household of {} ({})", household,
                        config.data_dir, fmt::join(known, ", "));
    }
  }
  return ok_status();
}

}  // namespace

Result<std::unique_ptr<RobotSimulator>> RobotSimulator::create(dds::ServiceContext& ctx,
                                                               const RobotSimConfig& config) {
  auto source = scene::DatasetSource::open(config.data_dir, config.form);
  if (!source) return source.error();
  if (auto checked = check_config(config, *source); !checked) return checked.error();
  auto calendar = RobotCalendar::create(config.start_date, config.utc_offset_min);
  if (!calendar) return calendar.error();
  std::unique_ptr<RobotSimulator> simulator(
      new RobotSimulator(config, std::move(*source), std::move(*calendar)));
  auto observations =
      dds::Writer<msg::RobotObservationPubSubType>::create(ctx, dds::topics::kRawObservations);
  if (!observations) return observations.error();
  simulator->observations_ = std::move(*observations);
  auto clock = dds::Writer<msg::RobotClockPubSubType>::create(ctx, dds::topics::kClock);
  if (!clock) return clock.error();
  simulator->clock_ = std::move(*clock);
  return simulator;
}

RobotSimulator::RobotSimulator(const RobotSimConfig& config, scene::DatasetSource source,
                               RobotCalendar calendar)
    : config_(config), source_(std::move(source)), calendar_(calendar) {
  if (config_.households.empty()) config_.households = source_.household_names();
}

Status RobotSimulator::run(const std::atomic<bool>& stop) {
  // Both topics keep their history (TRANSIENT_LOCAL), but a reader matched late gets the first
  // days late, after the clock ticks ingest then takes without them: wait for the readers.
  const std::string hint = "start streak-ingest --live, or lower --readers";
  const auto idle = [] {};
  if (auto matched = dds::await_readers(*observations_, config_.readers, stop, idle, hint);
      !matched) {
    return matched;
  }
  if (auto matched = dds::await_readers(*clock_, config_.readers, stop, idle, hint); !matched) {
    return matched;
  }
  RobotScript script(calendar_, config_.clock_period_s);
  for (const std::string& household : config_.households) {
    if (stop) break;
    if (auto played = play_household(household, script, stop); !played) return played;
  }
  const std::vector<RobotEvent> closing = script.finish();
  if (auto closed = publish(closing, stop); !closed) return closed;
  summary_.stopped = stop;
  for (const bool acknowledged : {observations_->wait_for_acknowledgments(std::chrono::seconds(30)),
                                  clock_->wait_for_acknowledgments(std::chrono::seconds(30))}) {
    if (!acknowledged) spdlog::warn("robot-sim: not every reader acknowledged the last samples");
  }
  log_summary();
  return ok_status();
}

Status RobotSimulator::play_household(const std::string& household, RobotScript& script,
                                      const std::atomic<bool>& stop) {
  auto logs = load_played_days(source_, household, config_.days, config_.max_days);
  if (!logs) return logs.error();
  ++summary_.n_households;
  for (const scene::DayLog& log : *logs) {
    if (stop) return ok_status();
    auto day = script.play(household, log);
    if (!day) return day.error();
    if (auto published = publish(day->events, stop); !published || stop) return published;
    ++summary_.n_days;
    spdlog::info(
        "robot-sim: {} {} day {} as robot day {} ({} to {}): {} observations ({} at the "
        "first time, {} moves), {} clock ticks",
        household, scene::split_name(log.split), log.index, day->calendar_day,
        calendar_.local_time(day->first_stamp_s), calendar_.local_time(day->end_stamp_s),
        day->n_observations(), day->n_snapshot_reports, day->n_move_reports, day->n_clock_ticks);
  }
  return ok_status();
}

Status RobotSimulator::publish(const std::vector<RobotEvent>& events,
                               const std::atomic<bool>& stop) {
  for (const RobotEvent& event : events) {
    wait_until_due(event.stamp_s, stop);
    if (stop) return ok_status();
    if (event.observation) {
      msg::RobotObservation observation = *event.observation;
      observation.seq(static_cast<std::uint64_t>(++summary_.n_observations));
      if (auto written = observations_->write(observation); !written) return written;
    } else {
      msg::RobotClock tick;
      tick.stamp_s(event.stamp_s);
      tick.last_seq(static_cast<std::uint64_t>(summary_.n_observations));
      if (auto written = clock_->write(tick); !written) return written;
      ++summary_.n_clock_ticks;
    }
    if (summary_.n_observations + summary_.n_clock_ticks == 1) {
      summary_.first_stamp_s = event.stamp_s;
    }
    summary_.last_stamp_s = event.stamp_s;
  }
  return ok_status();
}

void RobotSimulator::wait_until_due(double stamp_s, const std::atomic<bool>& stop) {
  if (config_.factor <= 0.0) return;
  if (!paced_) {
    paced_ = true;
    pace_origin_stamp_s_ = stamp_s;
    pace_origin_wall_s_ = wall_seconds();
  }
  const double due_s = pace_origin_wall_s_ + (stamp_s - pace_origin_stamp_s_) / config_.factor;
  // In short steps, so a stop request is seen during a long night at a low factor.
  for (double left_s = due_s - wall_seconds(); left_s > 0.0 && !stop;
       left_s = due_s - wall_seconds()) {
    std::this_thread::sleep_for(std::chrono::duration<double>(std::min(left_s, 0.05)));
  }
}

void RobotSimulator::log_summary() const {
  const RobotSimSummary& s = summary_;
  spdlog::info(
      "robot-sim: {}{} households, {} whole days, {} observations, {} clock ticks, robot "
      "time {} to {}",
      s.stopped ? "stopped after " : "", s.n_households, s.n_days, s.n_observations,
      s.n_clock_ticks, calendar_.local_time(s.first_stamp_s), calendar_.local_time(s.last_stamp_s));
}

}  // namespace streak::robot_sim
