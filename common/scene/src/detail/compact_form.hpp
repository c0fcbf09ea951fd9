// SPDX-License-Identifier: Apache-2.0
// The compact form's per-household reading: days.csv plus one event log per day, as DayLogs.
#pragma once

#include <filesystem>
#include <vector>

#include "streak/core/result.hpp"
#include "streak/scene/day_log.hpp"
#include "streak/scene/event_log.hpp"

namespace streak::scene::detail {

struct CompactDays {
  std::vector<DayRecord> records;  // days.csv rows
  std::vector<DayLog> logs;        // logs[i] belongs to records[i]
};

// Reads household_dir/days.csv and household_dir/{train,test}/NNN.csv for each of its rows;
// bad_rows applies to the event logs' rows (days.csv is always whole).
Result<CompactDays> read_compact_days(const std::filesystem::path& household_dir,
                                      BadRows bad_rows = BadRows::kFail);

}  // namespace streak::scene::detail
