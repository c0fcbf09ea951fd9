// SPDX-License-Identifier: Apache-2.0
// PrequentialScorer: online scoring of the predictions made on a stream of graph-state ticks, with
// the outcomes of the offline evaluation (evaluation.hpp, algorithm.md section 5) and the same
// counts for the same predictions. The state at tick s is the before-state of sample s, so the
// prediction made at tick s is scored against the states of ticks s+1 .. min(s+L, last tick of
// the day) (the after-states of samples s .. min(s+L-1, last sample)): per evaluated node the
// predicted first change is its PredictedMove's step (a move at a step beyond that window is
// ignored, as the evaluation's shorter rollout never makes it), the true first change the first
// later tick whose location differs from the node's location at s. A prediction is scored as soon
// as its window is complete: at most L are pending at a time. The last tick of a day has no sample
// after it and is not scored. Counts accumulate per model version that made the predictions.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "streak/core/result.hpp"
#include "streak/eval/evaluation.hpp"
#include "streak/eval/first_move.hpp"
#include "streak/scene/time_grid.hpp"
#include "streak/scene/types.hpp"

namespace streak::eval {

// The day a tick belongs to; (household, split, day) names it, session comes along.
struct DayKey {
  std::string household;
  std::int32_t session = 0;
  scene::Split split = scene::Split::kTrain;
  std::int32_t day = 0;

  bool same_day(const DayKey& other) const {
    return household == other.household && split == other.split && day == other.day;
  }
};

// One graph-state tick and the prediction made on it.
struct ScoredTick {
  DayKey day;
  std::uint32_t tick = 0;            // grid step within the day
  double time_min = 0.0;             // grid time of the state
  bool day_end = false;              // the day's last tick: closes the day
  scene::ParentVector state;         // size N, entries in [-1, N)
  std::vector<PredictedMove> moves;  // evaluated nodes only, each at most once, steps 0..L-1
  std::uint32_t model_version = 0;   // of the model that made the moves (0: none yet)
};

// A closed (or, in OpenDay, a partly scored) day's counts of one model version.
struct DayScore {
  DayKey day;
  std::uint32_t model_version = 0;
  std::int64_t n_ticks = 0;                 // predictions scored
  std::vector<OutcomeCounts> by_lookahead;  // size L: lookahead 0 (dt) .. L-1; each sums to
                                            // n_ticks x n_evaluated
};

// What a restart needs to go on with the open day: persist it after every add(), restore() it.
struct OpenDay {
  std::vector<DayScore> scored;     // counts of its predictions scored so far, per model version
  std::vector<ScoredTick> pending;  // its ticks still waiting for truth, in tick order
};

class PrequentialScorer {
 public:
  // rows: the evaluated nodes, ascending (the dynamic mask's nonzero rows); n_nodes: N;
  // n_lookahead: L, 1 .. scene::kMaxLookahead (the rollout's length). Checked.
  PrequentialScorer(std::vector<scene::NodeIndex> rows, std::int32_t n_nodes,
                    std::int32_t n_lookahead);

  // Feeds the next tick (its state and moves are checked against N, L and the rows, and abort
  // if they do not fit: the predict service validated them). Returns the scores of the day it
  // closed, one per model version that made a scored prediction, by version: the open day
  // closes before a tick of another (household, split, day), and with its day_end tick. A tick
  // of the open day that does not follow the previous one (a tick rejected or lost in between,
  // or a repeat) cannot be scored as the evaluation would: the pending predictions are dropped
  // (n_dropped) and scoring goes on from it.
  std::vector<DayScore> add(ScoredTick tick);

  // The open day (empty if none): what to persist after add().
  OpenDay open_day() const;
  // Continues a persisted open day; the scorer must be new (checked). Its pending ticks are fed
  // again. kValidation, naming the tick or version, unless they are consecutive ticks of one day
  // (none its last) that add() accepts and the scores are of that day with L lookaheads.
  Status restore(OpenDay open);

  std::int32_t n_lookahead() const { return n_lookahead_; }
  std::uint64_t n_dropped() const { return n_dropped_; }

 private:
  // A prediction waiting for the after-states of its window.
  struct Pending {
    ScoredTick tick;
    std::vector<FirstChanges> changes;  // per row; true_step == L: no true change seen yet
    std::int32_t n_seen = 0;            // after-states seen (ticks since)
  };

  Pending make_pending(ScoredTick tick) const;
  // Records the after-state `state` (the next tick) in every pending prediction; scores the ones
  // whose window is then complete.
  void observe(const scene::ParentVector& state);
  // Scores the prediction over the n_seen after-states it saw.
  void score(const Pending& pending);
  std::vector<DayScore> close_day();

  std::vector<scene::NodeIndex> rows_;
  std::int32_t n_nodes_;
  std::int32_t n_lookahead_;
  bool day_open_ = false;
  DayKey day_;                                // the open day
  std::uint32_t last_tick_ = 0;               // of the open day
  std::vector<Pending> pending_;              // oldest first, at most L
  std::map<std::uint32_t, DayScore> scored_;  // the open day's, by model version
  std::uint64_t n_dropped_ = 0;
};

}  // namespace streak::eval
