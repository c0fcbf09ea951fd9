// SPDX-License-Identifier: Apache-2.0
// The compact form's CSV readers: an event log read with both bad-row policies and then run
// through the DayAssembler, as the loader and streak-ingest do, and (for input that starts like
// one) a days.csv, which is read from a file.
#include <cstdint>
#include <string>

#include "fuzz_support.hpp"
#include "streak/scene/day_log.hpp"
#include "streak/scene/event_log.hpp"

namespace streak::fuzz {
namespace {

constexpr const char* kLabel = "fuzz.csv";

// Bounded, and each naming its FILE:LINE.
void check_skipped(const scene::EventLog& log) {
  check(log.skipped.size() <= scene::kMaxSkippedRows, "skipped rows within the limit");
  for (const std::string& reason : log.skipped) {
    check(names(reason, std::string(kLabel) + ":"), "a skipped row names FILE:LINE");
  }
}

// The rows as a day from the first row's time to the last's, through the assembler.
void assemble(const scene::EventLog& log, const TinyScene& scene) {
  if (log.observations.empty()) return;
  scene::DayLog day;
  day.first_time_min = log.observations.front().time_min;
  day.last_time_min = log.observations.back().time_min;
  day.observations = log.observations;
  day.source = kLabel;
  day.origins = log.lines;
  auto assembled = scene::assemble_day(day, scene.vocabulary, scene.household);
  if (assembled) {
    check_day(*assembled, scene.vocabulary);
  } else {
    check(names(assembled.error().message, kLabel), "an assembler error names the file");
  }
}

void read_days(const std::uint8_t* data, std::size_t size) {
  static const InputFile file("_days.csv");
  const auto& path = file.write(data, size);
  auto records = scene::read_day_records(path);
  if (!records) {
    check(names(records.error().message, path.string()), "a days.csv error names the file");
    return;
  }
  for (const scene::DayRecord& record : *records) {
    check(scene::is_day_time(record.first_time_min) && scene::is_day_time(record.last_time_min) &&
              record.first_time_min <= record.last_time_min,
          "days.csv times in range and in order");
  }
}

}  // namespace
}  // namespace streak::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace streak;
  static const fuzz::TinyScene scene = fuzz::tiny_scene();
  const std::string text(reinterpret_cast<const char*>(data), size);
  auto strict = scene::parse_event_log(fuzz::kLabel, text, scene::BadRows::kFail);
  auto lenient = scene::parse_event_log(fuzz::kLabel, text, scene::BadRows::kSkip);
  // Skipping bad rows never fails more than stopping at them, and agrees where nothing is bad.
  fuzz::check(!strict || lenient, "kSkip reads what kFail reads");
  if (strict) {
    fuzz::check(
        lenient->skipped.empty() && lenient->observations.size() == strict->observations.size(),
        "kSkip equals kFail on a clean file");
  } else {
    fuzz::check(fuzz::names(strict.error().message, fuzz::kLabel), "an error names the file");
  }
  if (lenient) {
    fuzz::check(lenient->lines.size() == lenient->observations.size(), "a line per row");
    fuzz::check_skipped(*lenient);
    fuzz::assemble(*lenient, scene);
  }
  if (text.starts_with("split,")) fuzz::read_days(data, size);
  return 0;
}
