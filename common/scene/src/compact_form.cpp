// SPDX-License-Identifier: Apache-2.0
// Reading a compact household's days: days.csv gives the list and each day's first and last
// state times (the last state may carry no row), the event logs give the rows.
#include "detail/compact_form.hpp"

namespace streak::scene::detail {

Result<CompactDays> read_compact_days(const std::filesystem::path& household_dir,
                                      BadRows bad_rows) {
  auto records = read_day_records(household_dir / "days.csv");
  if (!records) return records.error();
  CompactDays days;
  days.records = std::move(*records);
  for (const DayRecord& record : days.records) {
    const auto path =
        household_dir / split_name(record.split) / fmt::format("{:03d}.csv", record.index);
    auto log = read_event_log(path, bad_rows);
    DayLog day;
    day.split = record.split;
    day.index = record.index;
    day.first_time_min = record.first_time_min;
    day.last_time_min = record.last_time_min;
    if (!log) {
      // A bad day, not a bad household: with kSkip the other days still go through.
      if (bad_rows != BadRows::kSkip) return log.error();
      day.source = path.string();
      day.unreadable = log.error().message;
      days.logs.push_back(std::move(day));
      continue;
    }
    day.observations = std::move(log->observations);
    day.source = path.string();
    day.origins = std::move(log->lines);
    day.skipped_rows = std::move(log->skipped);
    days.logs.push_back(std::move(day));
  }
  return days;
}

}  // namespace streak::scene::detail
