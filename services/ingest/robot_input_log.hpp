// SPDX-License-Identifier: Apache-2.0
// RobotInputLog: what the robot sent a live ingest, in arrival order, in SQLite: each report, and
// between reports the newest robot time its clock gave (only that one matters to LiveDays, so a
// run of clock messages is one row). A restarted ingest replays it through LiveDays and gets the
// same stream, seq for seq, as before the restart (live_days.hpp), so the graph service misses
// nothing a crash took from ingest's memory.
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>

#include "streak/core/result.hpp"
#include "streak/scene/live_clock.hpp"
#include "streak/store/sqlite.hpp"

namespace streak::services {

class RobotInputLog {
 public:
  // Opens (creating) the log; ":memory:" keeps it for the process only.
  static Result<std::unique_ptr<RobotInputLog>> open(const std::filesystem::path& path);

  Status append(const scene::RobotReport& report);
  // Whether this very report (household, stamp, object and place) is logged: the robot's topics
  // deliver their recent history to a restarted ingest, and what it logged before is left out
  // (an identical report again would change nothing anyway).
  Result<bool> contains(const scene::RobotReport& report);
  // The robot's clock said stamp_s (merged into the clock row after the last report).
  Status append_clock(double stamp_s);

  // Every entry in arrival order.
  Status replay(const std::function<Status(const scene::RobotReport&)>& on_report,
                const std::function<Status(double stamp_s)>& on_clock) const;
  std::int64_t n_entries() const { return n_entries_; }

 private:
  RobotInputLog(std::unique_ptr<store::Database> db, store::Statement insert_report,
                store::Statement insert_clock, store::Statement update_clock,
                store::Statement find_report)
      : db_(std::move(db)),
        insert_report_(std::move(insert_report)),
        insert_clock_(std::move(insert_clock)),
        update_clock_(std::move(update_clock)),
        find_report_(std::move(find_report)) {}
  std::unique_ptr<store::Database> db_;
  // Prepared once: every report and clock tick of the robot goes through one of them.
  store::Statement insert_report_;
  store::Statement insert_clock_;
  store::Statement update_clock_;
  store::Statement find_report_;
  std::int64_t n_entries_ = 0;
  std::optional<std::int64_t> clock_row_;  // the last entry, if it is a clock row
  double clock_stamp_s_ = 0.0;
};

}  // namespace streak::services
