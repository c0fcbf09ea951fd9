// SPDX-License-Identifier: Apache-2.0
// Readers of the compact form's per-day files (README form (b)): an event log NNN.csv
// (time_min,object_id,relation,location_id) and a household's days.csv. These check the syntax
// only (columns, numbers, relation names) with "FILE:LINE: reason" errors; the rules about ids,
// time order and parents are the DayAssembler's, so every source of rows is checked alike.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "streak/core/result.hpp"
#include "streak/scene/observation.hpp"
#include "streak/scene/types.hpp"

namespace streak::scene {

inline constexpr const char* kEventLogHeader = "time_min,object_id,relation,location_id";
inline constexpr const char* kDaysHeader =
    "split,day,first_time_min,last_time_min,num_states,num_samples,num_moves,num_moved_objects";

// What a malformed row does: fail the file (the batch loader and `streak-dataset validate`, which
// must see a dataset whole), or be skipped and listed (streak-ingest: a bad row, not a bad
// household).
enum class BadRows { kFail, kSkip };

// The rows of one event-log file; lines[i] is the file line of observations[i]. skipped holds a
// "FILE:LINE: reason" per malformed row left out (BadRows::kSkip only).
struct EventLog {
  std::vector<Observation> observations;
  std::vector<std::int32_t> lines;
  std::vector<std::string> skipped;
};

// kIo if unreadable; kParse for an empty file or a wrong header, and with BadRows::kFail for a
// row with a wrong column count (also a truncated last line), a blank line, a non-numeric field
// or a relation other than INSIDE/ON; with BadRows::kSkip for more than kMaxSkippedRows of them.
Result<EventLog> read_event_log(const std::filesystem::path& path,
                                BadRows bad_rows = BadRows::kFail);
// The same for text already in memory; label stands for the file name in messages.
Result<EventLog> parse_event_log(std::string label, std::string text,
                                 BadRows bad_rows = BadRows::kFail);

// One row of days.csv.
struct DayRecord {
  Split split = Split::kTrain;
  std::int32_t index = 0;
  double first_time_min = 0.0;
  double last_time_min = 0.0;
  std::int32_t n_states = 0;
  std::int32_t n_samples = 0;
  std::int32_t n_moves = 0;
  std::int32_t n_moved_objects = 0;
  std::int32_t line = 0;  // line in days.csv, for messages
};

// "train" / "test".
const char* split_name(Split split);

// Reads days.csv; errors name the file and line.
Result<std::vector<DayRecord>> read_day_records(const std::filesystem::path& path);

}  // namespace streak::scene
