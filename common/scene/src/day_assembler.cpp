// SPDX-License-Identifier: Apache-2.0
// The incremental grid sampler of day_assembler.hpp, with the per-row validation rules.
#include "streak/scene/day_assembler.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "streak/scene/limits.hpp"

namespace streak::scene {
namespace {

constexpr double kNever = -std::numeric_limits<double>::infinity();

Status check_day_time(const char* what, double minutes) {
  if (is_day_time(minutes)) return ok_status();
  return make_error(ErrorCode::kValidation, "{} {} is outside a day's [0, {}] minutes", what,
                    minutes, kMaxDayMinutes);
}

}  // namespace

Result<Placement> resolve_placement(const Vocabulary& vocabulary, const HouseholdNodes& household,
                                    const Observation& observation) {
  const auto object = household.vocabulary_index_of(observation.object_id);
  if (!object) {
    return make_error(
        ErrorCode::kValidation, "unknown object id {} (not a node of {})", observation.object_id,
        vocabulary.index_of(observation.object_id) ? "this household" : "the vocabulary");
  }
  const auto location = household.vocabulary_index_of(observation.location_id);
  if (!location) {
    return make_error(
        ErrorCode::kValidation, "unknown location id {} (not a node of {})",
        observation.location_id,
        vocabulary.index_of(observation.location_id) ? "this household" : "the vocabulary");
  }
  const Node& node = vocabulary.node(*object);
  if (vocabulary.is_room(*object)) {
    return make_error(ErrorCode::kValidation, "room {} ({}) given a parent", node.id,
                      node.class_name);
  }
  if (*object == *location) {
    return make_error(ErrorCode::kValidation, "node {} ({}) given itself as parent", node.id,
                      node.class_name);
  }
  return Placement{*object, *location};
}

DayAssembler::DayAssembler(const Vocabulary& vocabulary, const HouseholdNodes& household,
                           double first_time_min, double dt_min)
    : vocabulary_(&vocabulary),
      household_(&household),
      first_time_min_(first_time_min),
      dt_min_(dt_min),
      grid_start_min_(std::floor(first_time_min / dt_min) * dt_min),
      state_(vocabulary.initial_state()),
      set_time_(static_cast<std::size_t>(vocabulary.size()), kNever),
      last_row_time_(first_time_min),
      advanced_to_(first_time_min) {
  // Household nodes get their parents from the first rows; until then they have none.
  for (std::int32_t local = 0; local < household.size(); ++local) {
    state_[static_cast<std::size_t>(household.vocabulary_index(local))] = kNoParent;
  }
}

Result<AssembledSteps> DayAssembler::add(const Observation& observation) {
  if (finished_) return make_error(ErrorCode::kState, "row after the end of the day");
  const double time = observation.time_min;
  if (Status valid = check_day_time("the day's first time", first_time_min_); !valid) {
    return valid.error();
  }
  if (Status valid = check_day_time("time", time); !valid) return valid.error();
  if (time < first_time_min_) {
    return make_error(ErrorCode::kValidation, "time {} is before the day's first time {}", time,
                      first_time_min_);
  }
  if (time < last_row_time_) {
    return make_error(ErrorCode::kValidation, "time goes backwards: {} after {}", time,
                      last_row_time_);
  }
  if (time < advanced_to_) {
    return make_error(ErrorCode::kValidation,
                      "time {} is before {}, up to which the day is already complete", time,
                      advanced_to_);
  }
  auto placement = resolve_placement(*vocabulary_, *household_, observation);
  if (!placement) return placement.error();
  const auto slot = static_cast<std::size_t>(placement->object);
  if (set_time_[slot] == time) {
    const Node& node = vocabulary_->node(placement->object);
    return make_error(ErrorCode::kValidation, "node {} ({}) given two parents at time {}", node.id,
                      node.class_name, time);
  }

  AssembledSteps out;
  if (time > first_time_min_) {
    if (auto closed = close_first_rows(); !closed) return closed.error();
    ++n_moves_;
  }
  emit_until(time, out);
  state_[slot] = placement->location;
  set_time_[slot] = time;
  last_row_time_ = time;
  return out;
}

Result<AssembledSteps> DayAssembler::advance(double time_min) {
  if (finished_) return make_error(ErrorCode::kState, "advance after the end of the day");
  if (Status valid = check_day_time("the day's first time", first_time_min_); !valid) {
    return valid.error();
  }
  if (Status valid = check_day_time("advance time", time_min); !valid) return valid.error();
  if (time_min < last_row_time_) {
    return make_error(ErrorCode::kValidation, "advance to {}, before the last row at {}", time_min,
                      last_row_time_);
  }
  AssembledSteps out;
  if (time_min > first_time_min_) {
    if (auto closed = close_first_rows(); !closed) return closed.error();
  }
  emit_until(time_min, out);
  advanced_to_ = std::max(advanced_to_, time_min);
  return out;
}

Result<AssembledSteps> DayAssembler::finish(double last_time_min) {
  if (finished_) return make_error(ErrorCode::kState, "day finished twice");
  if (Status valid = check_day_time("the day's first time", first_time_min_); !valid) {
    return valid.error();
  }
  if (Status valid = check_day_time("the day's last time", last_time_min); !valid) {
    return valid.error();
  }
  if (last_time_min < last_row_time_) {
    return make_error(ErrorCode::kValidation, "day ends at {}, before its last row at {}",
                      last_time_min, last_row_time_);
  }
  if (auto closed = close_first_rows(); !closed) return closed.error();
  AssembledSteps out;
  emit_until(std::ceil(last_time_min) + dt_min_, out);
  finished_ = true;
  return out;
}

Status DayAssembler::close_first_rows() {
  if (first_rows_closed_) return ok_status();
  for (std::int32_t local = 0; local < household_->size(); ++local) {
    const NodeIndex index = household_->vocabulary_index(local);
    if (!vocabulary_->is_room(index) && state_[static_cast<std::size_t>(index)] == kNoParent) {
      const Node& node = household_->node(local);
      return make_error(ErrorCode::kValidation,
                        "node {} ({}) has no parent after the first rows at time {}", node.id,
                        node.class_name, first_time_min_);
    }
  }
  first_state_ = state_;
  first_rows_closed_ = true;
  return ok_status();
}

void DayAssembler::emit_until(double limit_min, AssembledSteps& out) {
  while (true) {
    const double t = grid_start_min_ + static_cast<double>(next_tick_) * dt_min_;
    if (t >= limit_min) return;
    ++next_tick_;
    if (t < first_time_min_) continue;
    if (has_previous_) out.samples.push_back(Sample{t, previous_, state_});
    out.ticks.push_back(GridTick{t, state_});
    previous_ = state_;
    has_previous_ = true;
  }
}

}  // namespace streak::scene
