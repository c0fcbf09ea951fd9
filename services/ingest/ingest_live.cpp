// SPDX-License-Identifier: Apache-2.0
// Live mode of IngestService: the robot's observations and clock, logged, become the stream
// through scene::LiveDays (see ingest_service.hpp).
#include <algorithm>
#include <cmath>
#include <thread>

#include <spdlog/spdlog.h>

#include "ingest_service.hpp"
#include "live_publisher.hpp"
#include "streak/dds/wire.hpp"

namespace streak::services {

IngestService::~IngestService() { raw_inbox_.close(); }

Status IngestService::open_live() {
  if (Status valid = scene::validate_live_options(config_.live_options); !valid) return valid;
  auto log = RobotInputLog::open(config_.state_path.empty() ? ":memory:" : config_.state_path);
  if (!log) return log.error();
  input_log_ = std::move(*log);
  endpoints_.reader(dds::topics::kRawObservations, raw_, [this](msg::RobotObservation&& report) {
    raw_inbox_.push(RobotInput{std::move(report)});
  });
  endpoints_.reader(dds::topics::kClock, clock_, [this](msg::RobotClock&& tick) {
    raw_inbox_.push(RobotInput{std::move(tick)});
  });
  return endpoints_.status();
}

Status IngestService::run_live(const std::atomic<bool>& stop) {
  const scene::LiveOptions& live = config_.live_options;
  spdlog::info(
      "ingest: live: {} and {} -> {}; days begin at {:02}:{:02} local time (UTC{:+} min), "
      "reorder bound {} s, {} day(s) per learning session, input log {}{}",
      dds::topics::kRawObservations.name, dds::topics::kClock.name, dds::topics::kObservations.name,
      static_cast<int>(live.day_start_min) / 60, static_cast<int>(live.day_start_min) % 60,
      live.utc_offset_min, live.reorder_s, live.days_per_session,
      config_.state_path.empty() ? "in memory" : config_.state_path,
      config_.await_model ? "; each session's model is awaited before the next day" : "");
  // The observations are volatile: graph must be matched on this side before the first one.
  if (auto ready = wait_for_readers(stop); !ready || stop) return ready;
  auto position = await_graph_position(stop);
  if (!position) return position.error();
  if (stop) return ok_status();
  if (input_log_->n_entries() == 0 && position->next_seq > 1) {
    // Nothing to replay, though the graph has a stream: continue its seqs from here.
    spdlog::warn(
        "ingest: no logged input (no --state?): continuing streak-graph's stream at seq {}",
        position->next_seq);
    seq_base_ = position->next_seq - 1;
  }
  if (Status followed = follow_live(*position); !followed) return followed;
  while (!stop) {
    if (graph_restarted()) {
      if (Status followed = follow_live(*graph_position()); !followed) return followed;
    }
    if (auto input = raw_inbox_.pop(std::chrono::milliseconds(100))) {
      if (Status taken = take(*input); !taken) return taken;
    }
    if (Status released = release_clocks(); !released) return released;
    if (Status released = live_publisher_->release(); !released) return released;
    status_->heartbeat(live_days_->day_open() ? msg::STATE_BUSY : msg::STATE_IDLE,
                       fmt::format("{} day {}, {} live days, {} reports in the window, {} items "
                                   "held for a model",
                                   household_, day_, live_days_->n_days(), live_days_->n_waiting(),
                                   live_publisher_->n_held()));
  }
  // What was already received still goes in; the open day and session stay open for a restart.
  while (auto input = raw_inbox_.pop(std::chrono::milliseconds(0))) {
    if (Status taken = take(*input); !taken) return taken;
  }
  return ok_status();
}

Status IngestService::follow_live(const GraphPosition& position) {
  follow(position);
  live_publisher_ = std::make_unique<LivePublisher>(*this);
  auto live_days = scene::LiveDays::create(
      source_->vocabulary(),
      [this](const std::string& household) { return source_->household_nodes(household); },
      config_.live_options, *live_publisher_);
  if (!live_days) return live_days.error();
  live_days_ = std::move(*live_days);
  Status replayed = input_log_->replay(
      [this](const scene::RobotReport& report) {
        newest_robot_time_s_ = std::max(newest_robot_time_s_, report.stamp_s);
        return live_days_->offer(report);
      },
      [this](double stamp_s) {
        newest_clock_s_ = std::max(newest_clock_s_, stamp_s);
        newest_robot_time_s_ = std::max(newest_robot_time_s_, stamp_s);
        return live_days_->clock(stamp_s);
      });
  if (!replayed) return replayed;
  if (input_log_->n_entries() > 0) {
    spdlog::info(
        "ingest: replayed {} logged inputs of the robot up to seq {} ({} left out: the "
        "graph had them)",
        input_log_->n_entries(), seq_, n_skipped_);
  }
  return ok_status();
}

Status IngestService::take(const RobotInput& input) {
  status_->count_received();
  if (const auto* clock = std::get_if<msg::RobotClock>(&input)) {
    if (!std::isfinite(clock->stamp_s())) {
      status_->reject(dds::topics::kClock.name, "clock", "stamp is not a finite time");
      return ok_status();
    }
    auto held = held_as_jump(input, clock->stamp_s());
    if (!held) return held.error();
    if (*held) return ok_status();
    // The history a restarted ingest receives holds ticks it had logged: robot time only grows.
    if (clock->stamp_s() <= newest_clock_s_ && held_clocks_.empty()) {
      ++n_redelivered_;
      return ok_status();
    }
    // A tick may overtake the observations before it (another topic): it waits for them.
    if (!held_clocks_.empty() || clock->last_seq() > newest_robot_seq_) {
      held_clocks_.push_back({*clock, std::chrono::steady_clock::now()});
      // Held for order, not as a leap: the next tick's step is measured from this one.
      newest_robot_time_s_ = std::max(newest_robot_time_s_, clock->stamp_s());
      return ok_status();
    }
    return apply_clock(clock->stamp_s());
  }
  const auto& message = std::get<msg::RobotObservation>(input);
  newest_robot_seq_ = std::max(newest_robot_seq_, message.seq());
  auto report = dds::from_msg(message);
  if (!report) {
    status_->reject(dds::topics::kRawObservations.name,
                    fmt::format("{} stamp {:.3f} object {}", message.household(), message.stamp_s(),
                                message.object_id()),
                    report.error().message);
    return release_clocks();
  }
  auto logged_before = input_log_->contains(*report);
  if (!logged_before) return logged_before.error();
  if (*logged_before) {  // the topic's history after a restart
    ++n_redelivered_;
    return release_clocks();
  }
  auto held = held_as_jump(input, report->stamp_s);
  if (!held) return held.error();
  if (*held) return ok_status();
  // Logged before it is used: a crash in between replays it, never loses it.
  if (Status logged = input_log_->append(*report); !logged) return logged;
  newest_robot_time_s_ = std::max(newest_robot_time_s_, report->stamp_s);
  if (Status offered = live_days_->offer(*report); !offered) return offered;
  return release_clocks();
}

Status IngestService::apply_clock(double stamp_s) {
  if (Status logged = input_log_->append_clock(stamp_s); !logged) return logged;
  newest_clock_s_ = std::max(newest_clock_s_, stamp_s);
  newest_robot_time_s_ = std::max(newest_robot_time_s_, stamp_s);
  return live_days_->clock(stamp_s);
}

Result<bool> IngestService::held_as_jump(const RobotInput& input, double stamp_s) {
  const double max_step_s = config_.live_options.max_time_step_s;
  if (!std::isfinite(newest_robot_time_s_) || stamp_s <= newest_robot_time_s_ + max_step_s) {
    if (!jump_held_.empty()) {
      refuse_held_jump(fmt::format("robot time came back to {:.3f} s", stamp_s));
    }
    return false;
  }
  if (!jump_held_.empty() && std::abs(stamp_s - jump_held_.back().second) > max_step_s) {
    refuse_held_jump(fmt::format("the next input leapt again, to {:.3f} s", stamp_s));
  }
  jump_held_.emplace_back(input, stamp_s);
  if (jump_held_.size() < kJumpConfirmations) {
    spdlog::warn(
        "ingest: robot time leaps {:.0f} s past {:.3f} s (more than --max-time-step {:.0f} s); "
        "held until {} inputs in a row confirm it",
        stamp_s - newest_robot_time_s_, newest_robot_time_s_, max_step_s, kJumpConfirmations);
    return true;
  }
  spdlog::warn("ingest: robot time leapt {:.0f} s to {:.3f} s, confirmed by {} inputs; taken",
               jump_held_.front().second - newest_robot_time_s_, jump_held_.front().second,
               jump_held_.size());
  const auto confirmed = std::move(jump_held_);
  jump_held_.clear();
  newest_robot_time_s_ = confirmed.front().second;
  for (const auto& [held, held_stamp_s] : confirmed) {
    if (Status taken = take(held); !taken) return taken.error();
  }
  return true;
}

void IngestService::refuse_held_jump(const std::string& why) {
  for (const auto& [held, stamp_s] : jump_held_) {
    const bool is_clock = std::holds_alternative<msg::RobotClock>(held);
    status_->reject(
        is_clock ? dds::topics::kClock.name : dds::topics::kRawObservations.name,
        fmt::format("{} stamp {:.3f}", is_clock ? "clock" : "observation", stamp_s),
        fmt::format("a leap of {:.0f} s past robot time {:.3f} s, more than --max-time-step "
                    "{:.0f} s, not confirmed ({}); not logged",
                    stamp_s - newest_robot_time_s_, newest_robot_time_s_,
                    config_.live_options.max_time_step_s, why));
  }
  jump_held_.clear();
}

Status IngestService::release_clocks() {
  // Observations lost on the way (while ingest was down) must not hold the clock for good, nor
  // may the ticks held grow without bound.
  constexpr auto kClockHold = std::chrono::seconds(2);
  while (!held_clocks_.empty()) {
    const HeldClock& front = held_clocks_.front();
    if (front.tick.last_seq() > newest_robot_seq_) {
      const bool room = held_clocks_.size() < kMaxHeldClocks;
      if (room && std::chrono::steady_clock::now() - front.since < kClockHold) return ok_status();
      spdlog::warn(
          "ingest: clock tick {:.0f} s waited {} for the robot's observation {} (it has {}); "
          "taking it without",
          front.tick.stamp_s(),
          room ? fmt::format("{} s", kClockHold.count())
               : fmt::format("with {} ticks held", held_clocks_.size()),
          front.tick.last_seq(), newest_robot_seq_);
      newest_robot_seq_ = front.tick.last_seq();
    }
    const double stamp_s = front.tick.stamp_s();
    held_clocks_.pop_front();
    if (Status applied = apply_clock(stamp_s); !applied) return applied;
  }
  return ok_status();
}

}  // namespace streak::services
