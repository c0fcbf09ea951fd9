// SPDX-License-Identifier: Apache-2.0
// LiveDays: turns a robot's reports (household, robot-clock stamp, placement; nothing else) and
// its clock into the stream of learning sessions, days and rows that the dataset mode reads from
// files. The decisions, in robot time:
//  - days are cut at LiveOptions::day_start_min local time; a day's rows are its reports with
//    their minutes since the day's local midnight;
//  - a household's first day begins once its first reports placed every non-room node (the
//    survey; earlier reports wait), at the time of the report that completed it; every later day
//    begins at the cut with the robot's belief carried over as its first rows (a robot does not
//    see everything again each morning); a day ends at the next cut, its grid ending dt before it;
//  - reports wait in a ReorderWindow for reorder_s, so ones out of order within the bound are
//    placed in order and later ones are refused with the reason;
//  - while time passes without reports, the open day is advanced one dt grid point at a time, so
//    its ticks are final on the robot's clock, not at the next report; a day in which the robot
//    saw nothing change is a day like any other (its clock passed it);
//  - a learning session is one household's days_per_session consecutive days; it is also closed
//    when the robot reports from another household (a new context), and a day that opens with no
//    session open begins the next one.
// The output depends only on the reports in arrival order and the robot time reached before
// each: a replay of the same input (a restart) gives the same stream, however the clock ticked.
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "streak/core/result.hpp"
#include "streak/scene/day_assembler.hpp"
#include "streak/scene/live_clock.hpp"
#include "streak/scene/observation.hpp"
#include "streak/scene/time_grid.hpp"
#include "streak/scene/vocabulary.hpp"

namespace streak::scene {

struct LiveOptions {
  double day_start_min = 300.0;       // days begin at 05:00 local time (HOMER's end by 04:46)
  double utc_offset_min = 0.0;        // local time = UTC + this
  double reorder_s = 300.0;           // reports up to this late are put in order; later: refused
  double max_time_step_s = 86400.0;   // largest leap of robot time taken unconfirmed (ingest)
  std::int32_t days_per_session = 1;  // a learning session closes after this many days
  double dt_min = kDefaultDtMin;      // grid step
};

// kConfig for an option out of range (names it).
Status validate_live_options(const LiveOptions& options);

// Where the stream goes (ingest publishes it; a test or the offline runner collects it). Calls
// come in stream order: begin_session (begin_day row* advance* ... end_day)* end_session.
class LiveSink {
 public:
  virtual ~LiveSink() = default;
  // planned_days: days_per_session (a new context may close it earlier).
  virtual Status begin_session(const std::string& household, std::int32_t planned_days) = 0;
  // day: the household's live day number, 0 for its first; first_time_min as a day log's.
  virtual Status begin_day(std::int32_t day, double first_time_min) = 0;
  // A valid row of the open day (the first-time rows first).
  virtual Status row(const Observation& row) = 0;
  // The open day has every row before time_min (a dt grid point).
  virtual Status advance(double time_min) = 0;
  virtual Status end_day(double last_time_min) = 0;
  virtual Status end_session(std::int32_t n_days) = 0;
  // A report that does not go into the stream; source names it (household, stamp, object).
  virtual void reject(const std::string& source, const std::string& reason) = 0;
};

class LiveDays {
 public:
  using NodesOf = std::function<Result<HouseholdNodes>(const std::string& household)>;

  // vocabulary must outlive this; nodes_of loads a household's nodes the first time it appears
  // (an error rejects its reports). options must be valid (checked: kConfig).
  static Result<std::unique_ptr<LiveDays>> create(const Vocabulary& vocabulary, NodesOf nodes_of,
                                                  const LiveOptions& options, LiveSink& sink);

  // A report as received. Errors are the sink's; a bad report is rejected, not an error.
  Status offer(const RobotReport& report);
  // The robot's clock says stamp_s.
  Status clock(double stamp_s);

  // The state of the stream, for logs and status.
  const std::string& household() const { return household_; }
  bool day_open() const { return day_.has_value(); }
  std::int64_t n_days() const { return n_days_; }
  std::size_t n_waiting() const;  // reports in the window or waiting for a survey

 private:
  // A report's placement as the robot believes it now.
  struct Belief {
    Relation relation = Relation::kInside;
    std::int32_t location_id = 0;
  };
  struct Household {
    HouseholdNodes nodes;
    std::vector<std::optional<Belief>> belief;  // per household node (local index)
    bool surveyed = false;                      // every non-room node placed
    std::int32_t n_days = 0;                    // live days so far
  };
  struct OpenDay {
    std::int64_t calendar_day = 0;
    std::unique_ptr<DayAssembler> validator;
    double grid_start_min = 0.0;  // the day's grid, as the DayAssembler lays it
    double dt_min = 0.0;
    std::int64_t next_grid = 1;  // the next grid point to advance past: start + next_grid dt
    double last_row_min = 0.0;
    double next_grid_min() const {
      return grid_start_min + static_cast<double>(next_grid) * dt_min;
    }
  };
  static constexpr std::int64_t kNoDay = std::numeric_limits<std::int64_t>::min();

  LiveDays(const Vocabulary& vocabulary, NodesOf nodes_of, const LiveOptions& options,
           LiveCalendar calendar, ReorderWindow window, LiveSink& sink);
  Status process_released();
  // Robot time reached `moment`: closes the open day (and each next one) that ended, opens the
  // day it is in for a surveyed household, and advances the open day's grid up to it.
  Status pass_time(const LiveTime& moment);
  // Advances the open day past every grid point <= until_min (and before the day's end).
  Status advance_grid(double until_min);
  // A released report: its household's survey, a row of the open day, or a context switch.
  Status apply(const RobotReport& report);
  // Every non-room node of the household placed.
  bool surveyed(const Household& household) const;
  // The robot reports from another household: the day and session there end (nothing changes
  // if that household's nodes cannot be loaded: the report is rejected).
  Status switch_household(const RobotReport& report, const LiveTime& moment);
  Status open_day(std::int64_t calendar_day, double first_time_min);
  // end_min: when the day stopped (the next cut, or the robot left for another household).
  Status close_day(double end_min);
  Status end_session();
  std::string source_of(const RobotReport& report) const;

  const Vocabulary* vocabulary_;
  NodesOf nodes_of_;
  LiveOptions options_;
  LiveCalendar calendar_;
  ReorderWindow window_;
  LiveSink* sink_;

  std::map<std::string, Household> households_;  // std::map: nodes stay put for the validator
  std::string household_;                        // where the robot is ("" before any)
  std::optional<OpenDay> day_;
  // Time passing opens no day on or before this calendar day (the last closed, or the arrival
  // day in a household, whose day opens with its first report).
  std::int64_t last_closed_day_ = kNoDay;
  bool session_open_ = false;
  std::int32_t session_days_ = 0;
  std::int64_t n_days_ = 0;
};

}  // namespace streak::scene
