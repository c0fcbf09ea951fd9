// SPDX-License-Identifier: Apache-2.0
// Every wire-message validator of common/dds (wire.hpp) on messages built field by field from the
// fuzz bytes (what a rogue or broken peer can put on the wire after CDR decoding; fuzzing CDR
// itself would test Fast CDR, not us). A message a validator lets through must meet what the
// services then rely on: the limits of scene/limits.hpp and indices inside the vocabulary.
#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include <fuzzer/FuzzedDataProvider.h>

#include "fuzz_support.hpp"
#include "streak/dds/wire.hpp"

namespace streak::fuzz {
namespace {

// Vocabulary sizes around HOMER's 108 and the edges of int16.
std::size_t vocabulary_size(FuzzedDataProvider& in) {
  return in.ConsumeBool() ? in.ConsumeIntegralInRange<std::size_t>(0, 130)
                          : in.ConsumeIntegralInRange<std::size_t>(0, 40000);
}

// Mostly near n entries, so the index checks are reached, sometimes any length.
std::vector<std::int16_t> parent_sequence(FuzzedDataProvider& in, std::size_t n) {
  const std::size_t length = in.ConsumeBool() ? n
                                              : in.ConsumeIntegralInRange<std::size_t>(
                                                    0, std::min<std::size_t>(n + 2, 512));
  std::vector<std::int16_t> parent(length);
  for (std::int16_t& entry : parent) {
    entry = in.ConsumeBool() ? in.ConsumeIntegralInRange<std::int16_t>(-2, 130)
                             : in.ConsumeIntegral<std::int16_t>();
  }
  return parent;
}

// Day times and the doubles around them (negative, huge, NaN, infinities) alike.
double minutes(FuzzedDataProvider& in) {
  return in.ConsumeBool() ? in.ConsumeFloatingPointInRange<double>(-10.0, 3000.0)
                          : in.ConsumeFloatingPoint<double>();
}

std::string household(FuzzedDataProvider& in) {
  return in.ConsumeBool() ? "household" + std::to_string(in.ConsumeIntegral<std::uint8_t>())
                          : in.ConsumeRandomLengthString(300);
}

void parents(FuzzedDataProvider& in) {
  const std::size_t n = vocabulary_size(in);
  const std::vector<std::int16_t> wire = parent_sequence(in, n);
  auto parent = dds::from_wire(wire, n);
  if (!parent) return;
  check(parent->size() == n, "a parent vector of n entries");
  for (const scene::NodeIndex index : *parent) {
    check(index >= -1 && index < static_cast<scene::NodeIndex>(n), "a parent index in [-1, n)");
  }
  check(dds::to_wire(*parent) == wire, "to_wire undoes from_wire");
}

// The fields every validated message of a household's day must have in range.
void check_day_place(const std::string& name, std::uint32_t split, std::int32_t day) {
  check(!name.empty() && name.size() <= scene::kMaxNameLength, "a household name");
  check(split <= 1, "split 0 or 1");
  check(day >= 0 && day < scene::kMaxDays, "day in range");
}

void check_place(const std::string& name, std::int32_t session, std::uint8_t split,
                 std::int32_t day) {
  check_day_place(name, split, day);
  check(session >= 0 && session < scene::kMaxSessions, "session in range");
}

// Mostly values near the enum's, sometimes any.
std::uint32_t enum_value(FuzzedDataProvider& in) {
  return in.ConsumeBool() ? in.ConsumeIntegralInRange<std::uint32_t>(0, 5)
                          : in.ConsumeIntegral<std::uint32_t>();
}

void observation(FuzzedDataProvider& in) {
  msg::Observation message;
  message.household(household(in));
  message.seq(in.ConsumeIntegral<std::uint64_t>());
  message.split(static_cast<msg::Split>(enum_value(in)));
  message.day(in.ConsumeBool() ? in.ConsumeIntegralInRange<std::int32_t>(-2, 70)
                               : in.ConsumeIntegral<std::int32_t>());
  message.time_min(minutes(in));
  message.object_id(in.ConsumeIntegral<std::int32_t>());
  message.relation(static_cast<msg::Relation>(enum_value(in)));
  message.location_id(in.ConsumeIntegral<std::int32_t>());
  auto row = dds::from_msg(message);
  if (!row) return;
  check_day_place(message.household(), message.split(), message.day());
  check(scene::is_day_time(row->time_min), "a day time");
  check(row->relation == scene::Relation::kInside || row->relation == scene::Relation::kOn,
        "a known relation");
  check(row->object_id == message.object_id() && row->location_id == message.location_id(),
        "ids carried over");
}

void sample(FuzzedDataProvider& in) {
  const std::size_t n = vocabulary_size(in);
  msg::TrainingSample message;
  message.household(household(in));
  message.session(in.ConsumeBool() ? in.ConsumeIntegralInRange<std::int32_t>(-2, 10)
                                   : in.ConsumeIntegral<std::int32_t>());
  message.split(in.ConsumeIntegralInRange<std::uint8_t>(0, 3));
  message.day(in.ConsumeBool() ? in.ConsumeIntegralInRange<std::int32_t>(-2, 70)
                               : in.ConsumeIntegral<std::int32_t>());
  message.index_in_day(in.ConsumeIntegral<std::uint32_t>());
  message.seq(in.ConsumeIntegral<std::uint64_t>());
  message.time_min(minutes(in));
  message.before(parent_sequence(in, n));
  message.after(parent_sequence(in, n));
  auto sample = dds::from_msg(message, n);
  if (!sample) return;
  check_place(message.household(), message.session(), message.split(), message.day());
  check(message.index_in_day() < static_cast<std::uint32_t>(scene::kMaxSamplesPerDay),
        "sample index in range");
  check(scene::is_day_time(sample->time_min), "a day time");
  check(sample->before.size() == n && sample->after.size() == n, "vectors of n entries");
}

void session_event(FuzzedDataProvider& in) {
  msg::SessionEvent event;
  event.household(household(in));
  event.session(in.ConsumeBool() ? in.ConsumeIntegralInRange<std::int32_t>(-2, 10)
                                 : in.ConsumeIntegral<std::int32_t>());
  event.kind(static_cast<msg::SessionEventKind>(enum_value(in)));
  event.split(in.ConsumeIntegralInRange<std::uint8_t>(0, 3));
  event.day(in.ConsumeBool() ? in.ConsumeIntegralInRange<std::int32_t>(-2, 70)
                             : in.ConsumeIntegral<std::int32_t>());
  event.first_time_min(minutes(in));
  event.last_time_min(minutes(in));
  event.seq(in.ConsumeIntegral<std::uint64_t>());
  event.last_seq(in.ConsumeIntegral<std::uint64_t>());
  event.n_items(in.ConsumeIntegral<std::uint32_t>());
  event.n_train_days(in.ConsumeIntegral<std::uint32_t>());
  event.n_test_days(in.ConsumeIntegral<std::uint32_t>());
  if (!dds::check_session_event(event)) return;
  check_place(event.household(), event.session(), event.split(), event.day());
  check(event.kind() <= msg::TIME_ADVANCE, "a known kind");
  check(event.n_train_days() <= static_cast<std::uint32_t>(scene::kMaxDays) &&
            event.n_test_days() <= static_cast<std::uint32_t>(scene::kMaxDays),
        "day counts in range");
  check(event.kind() != msg::DAY_BEGIN || scene::is_day_time(event.first_time_min()),
        "DAY_BEGIN at a day time");
  check(event.kind() != msg::DAY_END || scene::is_day_time(event.last_time_min()),
        "DAY_END at a day time");
  check(event.kind() != msg::TIME_ADVANCE || scene::is_day_time(event.last_time_min()),
        "TIME_ADVANCE to a day time");
}

}  // namespace
}  // namespace streak::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace streak::fuzz;
  FuzzedDataProvider in(data, size);
  switch (in.ConsumeIntegralInRange<int>(0, 3)) {
    case 0: parents(in); break;
    case 1: observation(in); break;
    case 2: sample(in); break;
    default: session_event(in); break;
  }
  return 0;
}
