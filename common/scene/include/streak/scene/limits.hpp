// SPDX-License-Identifier: Apache-2.0
// Bounds on what a file or a message may describe, checked before anything is allocated from it:
// a time of 1e9 minutes must be an error naming its place, not a grid of a hundred million ticks.
// Generous for real data (HOMER days run 06:00 to about 01:00, 108 nodes, 60 days a household).
#pragma once

#include <cstddef>
#include <cstdint>

namespace streak::scene {

// A day's times are minutes since its midnight; a day may run past midnight, not past the next.
inline constexpr double kMaxDayMinutes = 2 * 1440.0;
// Learning sessions (households in order), days of one split, samples (grid ticks) of one day.
inline constexpr std::int32_t kMaxSessions = 1 << 16;
inline constexpr std::int32_t kMaxDays = 1 << 16;
inline constexpr std::int32_t kMaxSamplesPerDay = 1 << 16;
// States of one day (a raw routine's times; its graphs are one more): HOMER has at most 193.
inline constexpr std::int32_t kMaxStatesPerDay = 1 << 16;
// Malformed rows one event log may have skipped (BadRows::kSkip): each is kept as a message, and
// a file of junk lines is not a day with bad rows.
inline constexpr std::size_t kMaxSkippedRows = 1000;
// Household names and other identifiers carried as strings.
inline constexpr std::size_t kMaxNameLength = 256;
// Input files, on disk and after gzip decompression (a HOMER day is about 40 KB compressed and
// 1 MB decompressed): a gzip bomb or /dev/zero stops here.
inline constexpr std::uintmax_t kMaxInputBytes = std::uintmax_t{256} << 20;

// True for a finite time in [0, kMaxDayMinutes].
constexpr bool is_day_time(double minutes) { return minutes >= 0.0 && minutes <= kMaxDayMinutes; }

}  // namespace streak::scene
