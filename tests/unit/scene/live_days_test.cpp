// SPDX-License-Identifier: Apache-2.0
// Live mode in robot time: the calendar's day cut, the reorder window's bound, and LiveDays'
// sessions, days, rows and grid advances from reports and the clock, on the tiny household.
#include "streak/scene/live_days.hpp"

#include <string>
#include <vector>

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "scene_fixture.hpp"

namespace streak::scene {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

constexpr double kMonday = 1799020800.0;  // 2027-01-04 00:00 UTC
constexpr double kMinute = 60.0;
constexpr double kHour = 3600.0;
constexpr double kDay = 86400.0;

TEST(LiveCalendar, DaysBeginAtTheConfiguredLocalHour) {
  auto calendar = LiveCalendar::create(240.0, 0.0);
  ASSERT_TRUE(calendar.ok());
  const LiveTime before_cut = calendar->at(kMonday + kDay + 3 * kHour + 59 * kMinute);
  const LiveTime at_cut = calendar->at(kMonday + kDay + 4 * kHour);
  EXPECT_EQ(at_cut.day, before_cut.day + 1);
  EXPECT_DOUBLE_EQ(before_cut.time_min, 1440.0 + 239.0);  // Tuesday 03:59 is Monday's 27:59
  EXPECT_DOUBLE_EQ(at_cut.time_min, 240.0);
  EXPECT_EQ(at_cut.day, 20822 + 1);
}

TEST(LiveCalendar, LocalTimeIsUtcPlusTheOffset) {
  auto calendar = LiveCalendar::create(240.0, 60.0);  // UTC+1: 03:00 UTC is the cut
  ASSERT_TRUE(calendar.ok());
  EXPECT_DOUBLE_EQ(calendar->at(kMonday + 3 * kHour).time_min, 240.0);
  EXPECT_DOUBLE_EQ(calendar->at(kMonday + 3 * kHour - kMinute).time_min, 1440.0 + 239.0);
}

TEST(LiveCalendar, OutOfRangeSettingsAreConfigErrors) {
  EXPECT_EQ(LiveCalendar::create(1440.0, 0.0).error().code, ErrorCode::kConfig);
  EXPECT_EQ(LiveCalendar::create(-1.0, 0.0).error().code, ErrorCode::kConfig);
  EXPECT_EQ(LiveCalendar::create(240.0, 2000.0).error().code, ErrorCode::kConfig);
}

RobotReport report(double stamp_s, std::int32_t object, std::int32_t location,
                   const std::string& household = "home") {
  return RobotReport{household, stamp_s, object, Relation::kInside, location};
}

TEST(ReorderWindow, ReportsWithinTheBoundComeOutInStampOrder) {
  auto window = ReorderWindow::create(300.0);
  ASSERT_TRUE(window.ok());
  for (double stamp : {1000.0, 1200.0, 1100.0}) {
    ASSERT_TRUE(window->offer(report(stamp, 10, 3)).ok());
    window->reach(stamp);
  }
  EXPECT_TRUE(window->release().empty());  // robot time 1200: nothing is 300 s old yet
  window->reach(1450.0);
  const auto released = window->release();
  ASSERT_EQ(released.size(), 2U);
  EXPECT_DOUBLE_EQ(released[0].stamp_s, 1000.0);
  EXPECT_DOUBLE_EQ(released[1].stamp_s, 1100.0);
  EXPECT_EQ(window->n_held(), 1U);
}

TEST(ReorderWindow, AReportBeyondTheBoundIsRefusedWithHowLateItIs) {
  auto window = ReorderWindow::create(300.0);
  ASSERT_TRUE(window.ok());
  window->reach(2000.0);
  (void)window->release();  // watermark 1700
  const Status late = window->offer(report(1600.0, 10, 3));
  ASSERT_FALSE(late.ok());
  EXPECT_EQ(late.error().code, ErrorCode::kValidation);
  EXPECT_THAT(late.error().message, HasSubstr("100.000 s late"));
  EXPECT_TRUE(window->offer(report(1700.0, 10, 3)).ok());
}

// Writes what LiveDays decides as one line per call.
class RecordingSink : public LiveSink {
 public:
  Status begin_session(const std::string& household, std::int32_t planned_days) override {
    return note(fmt::format("session {} {}", household, planned_days));
  }
  Status begin_day(std::int32_t day, double first) override {
    return note(fmt::format("day {} from {}", day, first));
  }
  Status row(const Observation& row) override {
    return note(fmt::format("row {} {}->{}", row.time_min, row.object_id, row.location_id));
  }
  Status advance(double time_min) override {
    ++n_advances;
    last_advance = time_min;
    return ok_status();
  }
  Status end_day(double last) override { return note(fmt::format("end day at {}", last)); }
  Status end_session(std::int32_t n_days) override {
    return note(fmt::format("end session {}", n_days));
  }
  void reject(const std::string& source, const std::string& reason) override {
    rejects.push_back(source + ": " + reason);
  }

  Status note(std::string line) {
    lines.push_back(std::move(line));
    return ok_status();
  }
  std::vector<std::string> lines;
  std::vector<std::string> rejects;
  int n_advances = 0;
  double last_advance = 0.0;
};

class LiveDaysTest : public ::testing::Test {
 protected:
  std::unique_ptr<LiveDays> make(RecordingSink& sink, LiveOptions options = {}) {
    options.reorder_s = reorder_s_;
    options.day_start_min = 240.0;  // the cases below cut days at 04:00
    auto made = LiveDays::create(
        vocabulary_,
        [this](const std::string& name) -> Result<HouseholdNodes> {
          if (name == "nowhere") return make_error(ErrorCode::kValidation, "no nodes for nowhere");
          return household_;
        },
        options, sink);
    EXPECT_TRUE(made.ok());
    return std::move(*made);
  }
  // The full survey of the tiny household at `stamp`: table, cabinet, mug, plate.
  static void survey(LiveDays& live, double stamp, const std::string& household = "home") {
    for (auto [object, location] : {std::pair{2, 1}, {3, 1}, {10, 3}, {11, 3}}) {
      ASSERT_TRUE(live.offer(report(stamp, object, location, household)).ok());
    }
  }

  double reorder_s_ = 0.0;
  Vocabulary vocabulary_ = testing::tiny_vocabulary();
  HouseholdNodes household_ = testing::tiny_household(vocabulary_);
};

TEST_F(LiveDaysTest, TheFirstDayBeginsWhenTheSurveyIsComplete) {
  RecordingSink sink;
  auto live = make(sink);
  ASSERT_TRUE(live->offer(report(kMonday + 6 * kHour, 2, 1)).ok());
  EXPECT_TRUE(sink.lines.empty());  // the cabinet, mug and plate are still unplaced
  survey(*live, kMonday + 6 * kHour + 30);
  ASSERT_GE(sink.lines.size(), 6U);
  EXPECT_EQ(sink.lines[0], "session home 1");
  EXPECT_EQ(sink.lines[1], "day 0 from 360.5");
  EXPECT_EQ(sink.lines[2], "row 360.5 2->1");
  EXPECT_EQ(sink.lines[5], "row 360.5 11->3");
  EXPECT_TRUE(sink.rejects.empty());
}

TEST_F(LiveDaysTest, ADayEndsAtTheCutAndTheNextBeginsThereFromWhatTheRobotSaw) {
  RecordingSink sink;
  LiveOptions options;
  options.days_per_session = 2;
  auto live = make(sink, options);
  survey(*live, kMonday + 6 * kHour);
  ASSERT_TRUE(live->offer(report(kMonday + 20 * kHour, 10, 2)).ok());  // mug onto the table
  ASSERT_TRUE(live->clock(kMonday + kDay + 4 * kHour - 1).ok());
  EXPECT_EQ(sink.lines.back(), "row 1200 10->2");  // Tuesday 03:59:59 is still Monday
  EXPECT_DOUBLE_EQ(sink.last_advance, 1670.0);
  ASSERT_TRUE(live->clock(kMonday + kDay + 4 * kHour).ok());
  const std::vector<std::string> after_cut(sink.lines.end() - 6, sink.lines.end());
  EXPECT_THAT(after_cut, ElementsAre("end day at 1670", "day 1 from 240", "row 240 2->1",
                                     "row 240 3->1", "row 240 10->2", "row 240 11->3"));
  // Grid advances one dt at a time: 370 .. 1670 on Monday.
  EXPECT_EQ(sink.n_advances, (1670 - 370) / 10 + 1);
}

TEST_F(LiveDaysTest, ASessionClosesAfterItsDaysAndTheNextDayBeginsTheNext) {
  RecordingSink sink;
  LiveOptions options;
  options.days_per_session = 2;
  auto live = make(sink, options);
  survey(*live, kMonday + 6 * kHour);
  ASSERT_TRUE(live->clock(kMonday + 3 * kDay + 5 * kHour).ok());  // Thursday 05:00, at once
  std::vector<std::string> sessions;
  for (const auto& line : sink.lines) {
    if (line.starts_with("session") || line.starts_with("end") || line.starts_with("day")) {
      sessions.push_back(line);
    }
  }
  EXPECT_THAT(sessions,
              ElementsAre("session home 2", "day 0 from 360", "end day at 1670", "day 1 from 240",
                          "end day at 1670", "end session 2", "session home 2", "day 2 from 240",
                          "end day at 1670", "day 3 from 240"));
  EXPECT_EQ(live->n_days(), 3);
  EXPECT_EQ(sink.n_advances, 131 + 2 * 143 + 6);  // 370..1670, 250..1670 twice, 250..300
}

TEST_F(LiveDaysTest, AnotherHouseholdIsANewContextThatClosesTheSession) {
  RecordingSink sink;
  LiveOptions options;
  options.days_per_session = 5;
  auto live = make(sink, options);
  survey(*live, kMonday + 6 * kHour);
  survey(*live, kMonday + 9 * kHour, "second home");
  const std::vector<std::string> switched(sink.lines.begin() + 6, sink.lines.begin() + 10);
  EXPECT_THAT(switched, ElementsAre("end day at 530", "end session 1", "session second home 5",
                                    "day 0 from 540"));
  // Nodes that cannot be loaded: its reports are rejected and the robot stays where it was.
  ASSERT_TRUE(live->offer(report(kMonday + 10 * kHour, 10, 2, "nowhere")).ok());
  ASSERT_EQ(sink.rejects.size(), 1U);
  EXPECT_THAT(sink.rejects[0], HasSubstr("no nodes for nowhere"));
  EXPECT_EQ(live->household(), "second home");
  EXPECT_TRUE(live->day_open());
}

TEST_F(LiveDaysTest, OutOfOrderReportsWithinTheBoundArePlacedInOrderAndLaterOnesRefused) {
  reorder_s_ = 600.0;
  RecordingSink sink;
  auto live = make(sink);
  survey(*live, kMonday + 6 * kHour);
  ASSERT_TRUE(live->offer(report(kMonday + 7 * kHour, 10, 2)).ok());    // 07:00 mug
  ASSERT_TRUE(live->offer(report(kMonday + 6.9 * kHour, 11, 2)).ok());  // 06:54, late
  ASSERT_TRUE(live->clock(kMonday + 8 * kHour).ok());                   // releases both
  ASSERT_TRUE(live->offer(report(kMonday + 7.5 * kHour, 11, 3)).ok());  // 07:30: too late
  ASSERT_EQ(sink.rejects.size(), 1U);
  EXPECT_THAT(sink.rejects[0], HasSubstr("1200.000 s late"));
  const std::vector<std::string> rows(sink.lines.end() - 2, sink.lines.end());
  EXPECT_THAT(rows, ElementsAre("row 414 11->2", "row 420 10->2"));
}

TEST_F(LiveDaysTest, AReportOfThePlaceTheRobotBelievesIsNotARow) {
  RecordingSink sink;
  auto live = make(sink);
  survey(*live, kMonday + 6 * kHour);
  const auto n_lines = sink.lines.size();
  ASSERT_TRUE(live->offer(report(kMonday + 7 * kHour, 10, 3)).ok());
  EXPECT_EQ(sink.lines.size(), n_lines);
  EXPECT_TRUE(sink.rejects.empty());
}

TEST_F(LiveDaysTest, TheStreamDoesNotDependOnHowOftenTheClockTicks) {
  auto run = [this](double clock_period_s) {
    RecordingSink sink;
    reorder_s_ = 120.0;
    auto live = make(sink);
    survey(*live, kMonday + 6 * kHour);
    const std::vector<RobotReport> moves{report(kMonday + 7 * kHour, 10, 2),
                                         report(kMonday + 30 * kHour, 11, 2),
                                         report(kMonday + 31 * kHour, 10, 3)};
    double now = kMonday + 6 * kHour;
    for (const RobotReport& move : moves) {
      for (; now < move.stamp_s; now += clock_period_s) EXPECT_TRUE(live->clock(now).ok());
      EXPECT_TRUE(live->offer(move).ok());
    }
    EXPECT_TRUE(live->clock(kMonday + 2 * kDay + 5 * kHour).ok());
    sink.lines.push_back(fmt::format("advances {}", sink.n_advances));
    return sink.lines;
  };
  EXPECT_EQ(run(60.0), run(7 * kHour));
}

TEST_F(LiveDaysTest, ABadReportIsRejectedWithItsSourceAndTheDayGoesOn) {
  RecordingSink sink;
  auto live = make(sink);
  survey(*live, kMonday + 6 * kHour);
  ASSERT_TRUE(live->offer(report(kMonday + 7 * kHour, 99, 2)).ok());  // no node 99
  ASSERT_TRUE(live->offer(report(kMonday + 8 * kHour, 1, 2)).ok());   // a room given a parent
  ASSERT_EQ(sink.rejects.size(), 2U);
  EXPECT_THAT(sink.rejects[0], HasSubstr("object 99"));
  EXPECT_THAT(sink.rejects[0], HasSubstr("unknown object id 99"));
  EXPECT_THAT(sink.rejects[1], HasSubstr("room 1"));
  ASSERT_TRUE(live->offer(report(kMonday + 9 * kHour, 10, 2)).ok());
  EXPECT_EQ(sink.lines.back(), "row 540 10->2");
}

}  // namespace
}  // namespace streak::scene
