// SPDX-License-Identifier: Apache-2.0
// What a forged or broken message from the wire is refused for, before it can create a session,
// open a day or allocate from its fields (the inputs of the robustness issue's table).
#include "streak/dds/wire.hpp"

#include <cmath>
#include <functional>
#include <limits>
#include <string>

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

TEST(WireTest, EventTimesAreCheckedOnlyWhereTheKindUsesThem) {
  msg::SessionEvent train_end = good_day_end();
  train_end.kind(msg::TRAIN_END);
  train_end.last_time_min(0.0);
  train_end.first_time_min(std::nan(""));
  EXPECT_TRUE(check_session_event(train_end).ok());
}

}  // namespace
}  // namespace streak::dds
