// SPDX-License-Identifier: Apache-2.0
// DayLog: one day as observation rows plus its first and last state times, whichever form it was
// read from. The ingest service streams these rows; assemble_day() runs them through a
// DayAssembler to get the day's samples, naming the row's place in the source on error.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "streak/core/result.hpp"
#include "streak/scene/day_assembler.hpp"
#include "streak/scene/observation.hpp"
#include "streak/scene/types.hpp"
#include "streak/scene/vocabulary.hpp"

namespace streak::scene {

struct DayLog {
  Split split = Split::kTrain;
  std::int32_t index = 0;
  double first_time_min = 0.0;            // t0: times[0], the time of the first rows
  double last_time_min = 0.0;             // t1: times[K-1], the day's end (may carry no row)
  std::vector<Observation> observations;  // sorted by time, then household node index
  // Where each row came from, for messages: file line (compact form) or graph index (raw form).
  std::string source;
  std::vector<std::int32_t> origins;
  bool origins_are_graphs = false;
  // "FILE:LINE: reason" of each malformed row left out when read with BadRows::kSkip.
  std::vector<std::string> skipped_rows;
  // Read with BadRows::kSkip: why the whole day file was left out (too many malformed rows, a
  // routine that breaks the raw form); empty for a day that was read. Such a day has no rows.
  std::string unreadable;

  // "FILE:LINE" or "FILE: graph K" of row i.
  std::string where(std::size_t row) const;
};

// Feeds every row and the end to a DayAssembler. The Day carries the samples, the first state
// and the move count. Errors are the assembler's, prefixed with where(row) (or the source for
// errors at the day's end).
Result<Day> assemble_day(const DayLog& log, const Vocabulary& vocabulary,
                         const HouseholdNodes& household, double dt_min = kDefaultDtMin);

}  // namespace streak::scene
