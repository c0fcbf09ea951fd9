// SPDX-License-Identifier: Apache-2.0
// DayAssembler: turns one day's observation rows, fed one at a time, into the grid states and
// samples of README "Rebuilding reader.py's samples". The batch loader and the DDS graph service
// both use it, so their samples are identical by construction.
//
// Grid: t = floor(t0/dt)*dt, +dt, ... while t < ceil(t1) + dt; grid points t < t0 are skipped;
// the state at t is the latest state whose time is <= t; the first kept point only sets
// "previous", each later one gives Sample{t, previous, state at t}. A grid point is final once a
// row with a strictly later time arrives (rows at time t still belong to the state at t), or at
// finish(). States are over the whole vocabulary: nodes the household lacks keep their initial
// parent. Note that reader.py encodes the context time of a sample as t - dt (its prev_t); the
// Sample keeps the grid time t of its target state.
#pragma once

#include <cstdint>
#include <vector>

#include "streak/core/result.hpp"
#include "streak/scene/observation.hpp"
#include "streak/scene/time_grid.hpp"
#include "streak/scene/types.hpp"
#include "streak/scene/vocabulary.hpp"

namespace streak::scene {

// One final grid point: its time and the state in force (size N). Every kept grid point gives a
// tick, the first one included; this is what the graph service publishes per dt.
struct GridTick {
  double time_min = 0.0;
  ParentVector state;
};

// What one add() or finish() made final, in time order. samples.size() is ticks.size(), minus
// one for the call that emits the day's first tick.
struct AssembledSteps {
  std::vector<GridTick> ticks;
  std::vector<Sample> samples;
};

// The vocabulary indices (object, location) of a row's placement in `household`; kValidation
// (the reason only) for an id the household lacks, a room given a parent or a node given itself.
// The rule every row of a day obeys, also applied to a live household's first survey.
struct Placement {
  NodeIndex object = kNoParent;
  NodeIndex location = kNoParent;
};
Result<Placement> resolve_placement(const Vocabulary& vocabulary, const HouseholdNodes& household,
                                    const Observation& observation);

class DayAssembler {
 public:
  // vocabulary and household must outlive the assembler. first_time_min is the day's t0
  // (days.csv first_time_min, raw times[0]); the first rows must carry exactly this time.
  DayAssembler(const Vocabulary& vocabulary, const HouseholdNodes& household, double first_time_min,
               double dt_min = kDefaultDtMin);

  // Applies one row. Errors (kValidation; the message gives the reason only, callers prefix the
  // place): unknown object or location id, a room given a parent, a node given itself, a time
  // before t0 or before the previous row, a node given two parents at one time, and (checked on
  // the first row after the first-time rows) a non-room household node left without a parent.
  // kState after finish().
  Result<AssembledSteps> add(const Observation& observation);

  // Live mode: every row before time_min is in (the robot's clock passed it), so the grid points
  // before it are final and returned; a later row before time_min is an error (kValidation).
  // kValidation for a time before the last row or outside a day, kState after finish().
  Result<AssembledSteps> advance(double time_min);

  // Closes the day at last_time_min (days.csv last_time_min, raw times[K-1]) and returns the
  // remaining grid points up to the end rule. kValidation if last_time_min is before the last
  // row, or the first-time rows left a node without a parent; kState if called twice.
  Result<AssembledSteps> finish(double last_time_min);

  // Size N: the state after every row applied so far.
  const ParentVector& state() const { return state_; }
  // Size N: the state after the first-time rows (the day's first graph); complete once a later
  // row arrived or finish() ran.
  const ParentVector& first_state() const { return first_state_; }
  // Rows after the first-time rows (the day's parent changes).
  std::int32_t n_moves() const { return n_moves_; }
  bool finished() const { return finished_; }

 private:
  Status close_first_rows();
  // Emits every grid point t < limit_min that is not before t0, at the current state.
  void emit_until(double limit_min, AssembledSteps& out);

  const Vocabulary* vocabulary_;
  const HouseholdNodes* household_;
  double first_time_min_;
  double dt_min_;
  double grid_start_min_;
  std::int64_t next_tick_ = 0;  // next grid point is grid_start_min_ + next_tick_ * dt_min_
  bool has_previous_ = false;
  ParentVector previous_;
  ParentVector state_;
  ParentVector first_state_;
  std::vector<double> set_time_;  // per node: time of its latest row (-inf: none yet)
  double last_row_time_;
  double advanced_to_;  // advance()'s newest time: no row may come before it
  bool first_rows_closed_ = false;
  bool finished_ = false;
  std::int32_t n_moves_ = 0;
};

}  // namespace streak::scene
