// SPDX-License-Identifier: Apache-2.0
// The robot calendar: day d at minute t is start + d * 86400 + t * 60 seconds since the epoch,
// local midnight follows the UTC offset, and a bad date or offset is a config error.
#include "robot_calendar.hpp"

#include <gtest/gtest.h>

namespace streak::robot_sim {
namespace {

constexpr double kJan4th2027Utc = 1799020800.0;  // 2027-01-04 00:00 UTC

TEST(RobotCalendarTest, DayAndMinuteGiveTheStampSinceTheEpoch) {
  auto sut = RobotCalendar::create("2027-01-04", 0);
  ASSERT_TRUE(sut.ok()) << sut.error().message;
  EXPECT_EQ(sut->stamp_s(0, 0.0), kJan4th2027Utc);
  EXPECT_EQ(sut->stamp_s(2, 390.5), kJan4th2027Utc + 2 * 86400.0 + 390.5 * 60.0);
  EXPECT_EQ(sut->local_time(sut->stamp_s(0, 390.5)), "2027-01-04 06:30:30");
  // A day running past midnight stays that day's, at a time after 1440 minutes.
  EXPECT_EQ(sut->local_time(sut->stamp_s(27, 1500.0)), "2027-02-01 01:00:00");
}

TEST(RobotCalendarTest, UtcOffsetPutsMidnightAtLocalMidnight) {
  auto sut = RobotCalendar::create("2027-01-04", 60);
  ASSERT_TRUE(sut.ok()) << sut.error().message;
  EXPECT_EQ(sut->stamp_s(0, 360.0), kJan4th2027Utc + 5 * 3600.0);  // 06:00 at UTC+1 is 05:00 UTC
  EXPECT_EQ(sut->local_time(sut->stamp_s(0, 360.0)), "2027-01-04 06:00:00");
}

TEST(RobotCalendarTest, BadDateOrOffsetIsAConfigError) {
  for (const char* date :
       {"2027-02-30", "2027-13-01", "27-01-04", "2027-01-04T06", "1969-12-31", "2027-0a-04", ""}) {
    auto sut = RobotCalendar::create(date, 0);
    ASSERT_FALSE(sut.ok()) << date;
    EXPECT_EQ(sut.error().code, ErrorCode::kConfig);
    EXPECT_NE(sut.error().message.find("--start"), std::string::npos) << sut.error().message;
  }
  auto offset = RobotCalendar::create("2027-01-04", 15 * 60);
  ASSERT_FALSE(offset.ok());
  EXPECT_NE(offset.error().message.find("--utc-offset"), std::string::npos);
}

}  // namespace
}  // namespace streak::robot_sim
