// SPDX-License-Identifier: Apache-2.0
// Syntax-level reading of event logs and days.csv (see event_log.hpp).
#include "streak/scene/event_log.hpp"

#include "detail/csv_reader.hpp"
#include "streak/scene/limits.hpp"

namespace streak::scene {
namespace {

// One data row as an Observation; kParse naming the column or the relation.
Result<Observation> parse_row(const detail::CsvReader& reader) {
  auto time = reader.real(0, "time_min");
  if (!time) return time.error();
  auto object = reader.integer(1, "object_id");
  if (!object) return object.error();
  auto location = reader.integer(3, "location_id");
  if (!location) return location.error();
  const auto relation = parse_relation(reader.field(2));
  if (!relation) {
    return make_error(ErrorCode::kParse, "{}: unknown relation '{}' (expected INSIDE or ON)",
                      reader.where(), reader.field(2));
  }
  return Observation{*time, *object, *relation, *location};
}

Result<EventLog> read_rows(detail::CsvReader& reader, BadRows bad_rows) {
  if (auto header = reader.expect_header(kEventLogHeader); !header) return header.error();
  EventLog log;
  while (true) {
    auto more = reader.next_row(4);
    if (more && !*more) break;
    Result<Observation> row = more ? parse_row(reader) : Result<Observation>(more.error());
    if (!row) {
      if (bad_rows == BadRows::kFail) return row.error();
      // A 64 MB file of "x" lines was 33 million messages and 4.2 GB.
      if (log.skipped.size() == kMaxSkippedRows) {
        return make_error(ErrorCode::kParse, "{}: more than {} malformed rows (the first: {})",
                          reader.label(), kMaxSkippedRows, log.skipped.front());
      }
      log.skipped.push_back(row.error().message);  // the reader is already past the bad line
      continue;
    }
    log.observations.push_back(*row);
    log.lines.push_back(reader.line());
  }
  return log;
}

}  // namespace

Result<EventLog> read_event_log(const std::filesystem::path& path, BadRows bad_rows) {
  auto reader = detail::CsvReader::open(path);
  if (!reader) return reader.error();
  return read_rows(*reader, bad_rows);
}

Result<EventLog> parse_event_log(std::string label, std::string text, BadRows bad_rows) {
  auto reader = detail::CsvReader::from_text(std::move(label), std::move(text));
  return read_rows(reader, bad_rows);
}

const char* split_name(Split split) { return split == Split::kTrain ? "train" : "test"; }

Result<std::vector<DayRecord>> read_day_records(const std::filesystem::path& path) {
  auto reader = detail::CsvReader::open(path);
  if (!reader) return reader.error();
  if (auto header = reader->expect_header(kDaysHeader); !header) return header.error();
  std::vector<DayRecord> records;
  while (true) {
    auto more = reader->next_row(8);
    if (!more) return more.error();
    if (!*more) break;
    DayRecord record;
    if (reader->field(0) == "train") {
      record.split = Split::kTrain;
    } else if (reader->field(0) == "test") {
      record.split = Split::kTest;
    } else {
      return make_error(ErrorCode::kParse, "{}: unknown split '{}'", reader->where(),
                        reader->field(0));
    }
    auto index = reader->integer(1, "day");
    auto first = reader->real(2, "first_time_min");
    auto last = reader->real(3, "last_time_min");
    auto states = reader->integer(4, "num_states");
    auto samples = reader->integer(5, "num_samples");
    auto moves = reader->integer(6, "num_moves");
    auto moved = reader->integer(7, "num_moved_objects");
    if (!first) return first.error();
    if (!last) return last.error();
    for (const auto* field : {&index, &states, &samples, &moves, &moved}) {
      if (!*field) return field->error();
    }
    for (const auto& [name, minutes] :
         {std::pair{"first_time_min", *first}, {"last_time_min", *last}}) {
      if (!is_day_time(minutes)) {
        return make_error(ErrorCode::kValidation, "{}: {} {} is outside a day's [0, {}] minutes",
                          reader->where(), name, minutes, kMaxDayMinutes);
      }
    }
    if (*last < *first) {
      return make_error(ErrorCode::kValidation, "{}: last_time_min {} before first_time_min {}",
                        reader->where(), *last, *first);
    }
    record.index = *index;
    record.first_time_min = *first;
    record.last_time_min = *last;
    record.n_states = *states;
    record.n_samples = *samples;
    record.n_moves = *moves;
    record.n_moved_objects = *moved;
    record.line = reader->line();
    records.push_back(record);
  }
  return records;
}

}  // namespace streak::scene
