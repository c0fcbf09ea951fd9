// SPDX-License-Identifier: Apache-2.0
// What a forged or broken message from the wire is refused for, before it can create a session,
// open a day or allocate from its fields (the inputs of the robustness issue's table).
#include "streak/dds/wire.hpp"

#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <utility>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace streak::dds {
namespace {

using ::testing::HasSubstr;

constexpr std::size_t kNodes = 4;

msg::TrainingSample good_sample() {
  msg::TrainingSample sample;
  sample.household("household0");
  sample.session(2);
  sample.split(0);
  sample.day(7);
  sample.index_in_day(12);
  sample.time_min(480.0);
  sample.before({-1, 0, 0, 1});
  sample.after({-1, 0, 1, 1});
  return sample;
}

msg::SessionEvent good_day_end() {
  msg::SessionEvent event;
  event.household("household0");
  event.session(2);
  event.kind(msg::DAY_END);
  event.day(7);
  event.first_time_min(360.0);
  event.last_time_min(1450.0);
  return event;
}

TEST(WireTest, AGoodSampleAndEventPass) {
  auto sample = from_msg(good_sample(), kNodes);
  ASSERT_TRUE(sample.ok()) << sample.error().message;
  EXPECT_DOUBLE_EQ(sample->time_min, 480.0);
  EXPECT_TRUE(check_session_event(good_day_end()).ok());
}

struct Forgery {
  const char* what;
  std::function<void(msg::TrainingSample&)> apply;
  const char* reason;
};

TEST(WireTest, ForgedSampleFieldsAreRefusedWithTheReason) {
  const Forgery forgeries[] = {
      {"session -7", [](auto& s) { s.session(-7); }, "session -7 outside [0, 65536)"},
      {"session INT_MAX", [](auto& s) { s.session(std::numeric_limits<std::int32_t>::max()); },
       "session 2147483647 outside"},
      {"day -5", [](auto& s) { s.day(-5); }, "day -5 outside"},
      {"split 7", [](auto& s) { s.split(7); }, "split 7 is neither 0 (train) nor 1 (test)"},
      {"index 1e6", [](auto& s) { s.index_in_day(1000000); }, "sample index 1000000 outside"},
      {"time 1e308", [](auto& s) { s.time_min(1e308); }, "outside a day's [0, 2880] minutes"},
      {"time NaN", [](auto& s) { s.time_min(std::nan("")); }, "time nan outside"},
      {"no household", [](auto& s) { s.household(""); }, "household name of 0 characters"},
      {"long household", [](auto& s) { s.household(std::string(300, 'h')); },
       "household name of 300 characters"},
      {"short vector",
       [](auto& s) {
         s.after({0, 0});
       },
       "after: parent vector has 2 entries"},
      {"parent index",
       [](auto& s) {
         s.before({-1, 0, 9, 1});
       },
       "before: node 2 has parent"},
  };
  for (const Forgery& forgery : forgeries) {
    msg::TrainingSample sample = good_sample();
    forgery.apply(sample);
    auto refused = from_msg(sample, kNodes);
    ASSERT_FALSE(refused.ok()) << forgery.what;
    EXPECT_EQ(refused.error().code, ErrorCode::kValidation) << forgery.what;
    EXPECT_THAT(refused.error().message, HasSubstr(forgery.reason)) << forgery.what;
  }
}

TEST(WireTest, ForgedSessionEventsAreRefusedWithTheReason) {
  msg::SessionEvent late_end = good_day_end();
  late_end.last_time_min(1e7);  // once grew streak-graph from 18 MB to 594 MB
  auto refused = check_session_event(late_end);
  ASSERT_FALSE(refused.ok());
  EXPECT_THAT(refused.error().message, HasSubstr("last time 10000000 outside a day's"));

  msg::SessionEvent begin = good_day_end();
  begin.kind(msg::DAY_BEGIN);
  begin.first_time_min(-1.0);
  EXPECT_THAT(check_session_event(begin).error().message, HasSubstr("first time -1 outside"));

  msg::SessionEvent negative = good_day_end();
  negative.session(-7);
  EXPECT_THAT(check_session_event(negative).error().message, HasSubstr("session -7 outside"));

  msg::SessionEvent many_days = good_day_end();
  many_days.kind(msg::SESSION_BEGIN);
  many_days.n_train_days(1u << 30);
  EXPECT_THAT(check_session_event(many_days).error().message,
              HasSubstr("1073741824 days in a split"));

  msg::SessionEvent unknown = good_day_end();
  unknown.kind(static_cast<msg::SessionEventKind>(42));
  EXPECT_THAT(check_session_event(unknown).error().message, HasSubstr("unknown event kind 42"));
}

msg::Observation good_observation() {
  msg::Observation observation;
  observation.household("household0");
  observation.split(msg::SPLIT_TEST);
  observation.day(3);
  observation.time_min(1500.5);
  observation.object_id(10);
  observation.relation(msg::RELATION_ON);
  observation.location_id(2);
  return observation;
}

TEST(WireTest, AGoodObservationPasses) {
  auto row = from_msg(good_observation());
  ASSERT_TRUE(row.ok()) << row.error().message;
  EXPECT_DOUBLE_EQ(row->time_min, 1500.5);
  EXPECT_EQ(row->object_id, 10);
  EXPECT_EQ(row->relation, scene::Relation::kOn);
  EXPECT_EQ(row->location_id, 2);
}

// A live observation opens the ingest's day (its split, day and time) and names the household
// it looks up: found missing while writing the wire fuzz target's checks.
TEST(WireTest, ForgedObservationFieldsAreRefusedWithTheReason) {
  const std::pair<std::function<void(msg::Observation&)>, const char*> forgeries[] = {
      {[](auto& o) { o.household(""); }, "household name of 0 characters"},
      {[](auto& o) { o.household(std::string(100000, 'h')); }, "household name of 100000"},
      {[](auto& o) { o.split(static_cast<msg::Split>(7)); }, "split 7 is neither"},
      {[](auto& o) { o.day(-5); }, "day -5 outside"},
      {[](auto& o) { o.day(std::numeric_limits<std::int32_t>::max()); }, "day 2147483647"},
      {[](auto& o) { o.time_min(1e9); }, "time 1000000000 outside a day's"},
      {[](auto& o) { o.time_min(std::nan("")); }, "time nan outside"},
      {[](auto& o) { o.relation(static_cast<msg::Relation>(7)); }, "unknown relation value 7"},
  };
  for (const auto& [apply, reason] : forgeries) {
    msg::Observation observation = good_observation();
    apply(observation);
    auto refused = from_msg(observation);
    ASSERT_FALSE(refused.ok()) << reason;
    EXPECT_EQ(refused.error().code, ErrorCode::kValidation) << reason;
    EXPECT_THAT(refused.error().message, HasSubstr(reason));
  }
}

TEST(WireTest, EventTimesAreCheckedOnlyWhereTheKindUsesThem) {
  msg::SessionEvent train_end = good_day_end();
  train_end.kind(msg::TRAIN_END);
  train_end.last_time_min(0.0);
  train_end.first_time_min(std::nan(""));
  EXPECT_TRUE(check_session_event(train_end).ok());
}

}  // namespace
}  // namespace streak::dds
