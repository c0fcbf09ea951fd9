// SPDX-License-Identifier: Apache-2.0
// Sessions, days and rows from a robot's reports and clock (see live_days.hpp).
#include "streak/scene/live_days.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace streak::scene {

Status validate_live_options(const LiveOptions& options) {
  if (auto calendar = LiveCalendar::create(options.day_start_min, options.utc_offset_min);
      !calendar) {
    return calendar.error();
  }
  if (auto window = ReorderWindow::create(options.reorder_s); !window) return window.error();
  if (options.days_per_session < 1) {
    return make_error(ErrorCode::kConfig, "days per session {} must be >= 1",
                      options.days_per_session);
  }
  if (!(options.max_time_step_s > 0.0) || !std::isfinite(options.max_time_step_s)) {
    return make_error(ErrorCode::kConfig, "largest time step {} s must be a positive number",
                      options.max_time_step_s);
  }
  if (!(options.dt_min > 0.0) || options.dt_min > kMinutesPerDay) {
    return make_error(ErrorCode::kConfig, "dt {} min must be in (0, 1440]", options.dt_min);
  }
  return ok_status();
}

Result<std::unique_ptr<LiveDays>> LiveDays::create(const Vocabulary& vocabulary, NodesOf nodes_of,
                                                   const LiveOptions& options, LiveSink& sink) {
  if (Status valid = validate_live_options(options); !valid) return valid.error();
  auto calendar = LiveCalendar::create(options.day_start_min, options.utc_offset_min);
  auto window = ReorderWindow::create(options.reorder_s);
  return std::unique_ptr<LiveDays>(
      new LiveDays(vocabulary, std::move(nodes_of), options, *calendar, std::move(*window), sink));
}

LiveDays::LiveDays(const Vocabulary& vocabulary, NodesOf nodes_of, const LiveOptions& options,
                   LiveCalendar calendar, ReorderWindow window, LiveSink& sink)
    : vocabulary_(&vocabulary),
      nodes_of_(std::move(nodes_of)),
      options_(options),
      calendar_(calendar),
      window_(std::move(window)),
      sink_(&sink) {}

std::size_t LiveDays::n_waiting() const { return window_.n_held(); }

std::string LiveDays::source_of(const RobotReport& report) const {
  return fmt::format("{} stamp {:.3f} object {}", report.household, report.stamp_s,
                     report.object_id);
}

Status LiveDays::offer(const RobotReport& report) {
  if (Status taken = window_.offer(report); !taken) {
    sink_->reject(source_of(report), taken.error().message);
    return ok_status();
  }
  window_.reach(report.stamp_s);
  return process_released();
}

Status LiveDays::clock(double stamp_s) {
  window_.reach(stamp_s);
  return process_released();
}

Status LiveDays::process_released() {
  for (const RobotReport& report : window_.release()) {
    if (Status passed = pass_time(calendar_.at(report.stamp_s)); !passed) return passed;
    if (Status applied = apply(report); !applied) return applied;
  }
  if (!std::isfinite(window_.watermark())) return ok_status();
  return pass_time(calendar_.at(window_.watermark()));
}

Status LiveDays::pass_time(const LiveTime& moment) {
  // Days follow each other while robot time passes: one the robot saw no change in still is a
  // day (and the stream stays the same however coarsely the clock ticked).
  while (day_ && moment.day > day_->calendar_day) {
    const std::int64_t next_day = day_->calendar_day + 1;
    if (Status advanced = advance_grid(calendar_.day_end_min()); !advanced) return advanced;
    if (Status ended = close_day(calendar_.day_end_min()); !ended) return ended;
    if (Status opened = open_day(next_day, calendar_.day_start_min()); !opened) return opened;
  }
  if (!day_ && !household_.empty() && households_.at(household_).surveyed &&
      moment.day > last_closed_day_) {
    if (Status opened = open_day(moment.day, calendar_.day_start_min()); !opened) return opened;
  }
  if (!day_) return ok_status();
  return advance_grid(moment.time_min);
}

Status LiveDays::advance_grid(double until_min) {
  // A grid point q is final once every row before it is in: at robot time q.
  while (day_->next_grid_min() <= until_min && day_->next_grid_min() < calendar_.day_end_min()) {
    const double q = day_->next_grid_min();
    if (auto advanced = day_->validator->advance(q); !advanced) {
      sink_->reject(fmt::format("{} live day {} at {} min", household_, day_->calendar_day, q),
                    advanced.error().message);
    }
    if (Status sent = sink_->advance(q); !sent) return sent;
    ++day_->next_grid;
  }
  return ok_status();
}

Status LiveDays::apply(const RobotReport& report) {
  if (report.household != household_) {
    if (Status switched = switch_household(report, calendar_.at(report.stamp_s)); !switched) {
      return switched;
    }
    if (report.household != household_) return ok_status();  // rejected
  }
  const LiveTime moment = calendar_.at(report.stamp_s);
  Household& household = households_.at(household_);
  const Observation row{moment.time_min, report.object_id, report.relation, report.location_id};
  auto placement = resolve_placement(*vocabulary_, household.nodes, row);
  if (!placement) {
    sink_->reject(source_of(report), placement.error().message);
    return ok_status();
  }
  auto& belief = household.belief[static_cast<std::size_t>(placement->object)];
  if (!household.surveyed || !day_) {
    // The survey of a new household, or the first report back in one the robot knows: the
    // day begins now, from what the robot believes.
    belief = Belief{report.relation, report.location_id};
    if (!household.surveyed) {
      if (!surveyed(household)) return ok_status();
      household.surveyed = true;
    }
    return open_day(moment.day, moment.time_min);
  }
  if (belief && belief->relation == report.relation && belief->location_id == report.location_id) {
    return ok_status();  // seen where it was: nothing happened
  }
  if (auto added = day_->validator->add(row); !added) {
    sink_->reject(source_of(report), added.error().message);
    return ok_status();
  }
  belief = Belief{report.relation, report.location_id};
  day_->last_row_min = row.time_min;
  return sink_->row(row);
}

bool LiveDays::surveyed(const Household& household) const {
  for (std::int32_t local = 0; local < household.nodes.size(); ++local) {
    const NodeIndex index = household.nodes.vocabulary_index(local);
    if (!vocabulary_->is_room(index) && !household.belief[static_cast<std::size_t>(index)]) {
      return false;
    }
  }
  return true;
}

Status LiveDays::switch_household(const RobotReport& report, const LiveTime& moment) {
  if (!households_.contains(report.household)) {
    auto nodes = nodes_of_(report.household);
    if (!nodes) {
      sink_->reject(source_of(report), nodes.error().message);
      return ok_status();
    }
    Household fresh;
    fresh.nodes = std::move(*nodes);
    fresh.belief.resize(static_cast<std::size_t>(vocabulary_->size()));
    households_.emplace(report.household, std::move(fresh));
  }
  // The robot left: the day ends where the other household's report begins.
  if (day_) {
    if (Status ended = close_day(moment.time_min); !ended) return ended;
  }
  if (session_open_) {
    if (Status ended = end_session(); !ended) return ended;
  }
  household_ = report.household;
  // Its day opens with this report, not at the start of the calendar day.
  last_closed_day_ = moment.day;
  return ok_status();
}

Status LiveDays::open_day(std::int64_t calendar_day, double first_time_min) {
  Household& household = households_.at(household_);
  if (!session_open_) {
    if (Status begun = sink_->begin_session(household_, options_.days_per_session); !begun) {
      return begun;
    }
    session_open_ = true;
    session_days_ = 0;
  }
  if (Status begun = sink_->begin_day(household.n_days, first_time_min); !begun) return begun;
  OpenDay day;
  day.calendar_day = calendar_day;
  day.validator = std::make_unique<DayAssembler>(*vocabulary_, household.nodes, first_time_min,
                                                 options_.dt_min);
  day.grid_start_min = std::floor(first_time_min / options_.dt_min) * options_.dt_min;
  day.dt_min = options_.dt_min;
  day.next_grid = 1;
  day.last_row_min = first_time_min;
  day_ = std::move(day);
  // What the robot believes at the day's first time: its first rows.
  for (std::int32_t local = 0; local < household.nodes.size(); ++local) {
    const NodeIndex index = household.nodes.vocabulary_index(local);
    const auto& belief = household.belief[static_cast<std::size_t>(index)];
    if (!belief) continue;
    const Observation row{first_time_min, household.nodes.node(local).id, belief->relation,
                          belief->location_id};
    if (auto added = day_->validator->add(row); !added) {
      return make_error(ErrorCode::kState, "{}: the carried placement of node {} is refused: {}",
                        household_, row.object_id, added.error().message);
    }
    if (Status sent = sink_->row(row); !sent) return sent;
  }
  return ok_status();
}

Status LiveDays::close_day(double end_min) {
  // The grid ends dt before the day does, so the next day's first tick is not repeated.
  const double last_time_min = std::max(day_->last_row_min, end_min - options_.dt_min);
  if (auto finished = day_->validator->finish(last_time_min); !finished) {
    sink_->reject(fmt::format("{} live day {} end", household_, day_->calendar_day),
                  finished.error().message);
  }
  Household& household = households_.at(household_);
  ++household.n_days;
  ++n_days_;
  ++session_days_;
  last_closed_day_ = day_->calendar_day;
  day_.reset();
  if (Status ended = sink_->end_day(last_time_min); !ended) return ended;
  if (session_days_ >= options_.days_per_session) return end_session();
  return ok_status();
}

Status LiveDays::end_session() {
  session_open_ = false;
  return sink_->end_session(session_days_);
}

}  // namespace streak::scene
