// SPDX-License-Identifier: Apache-2.0
// DayAssembler: the grid rule of README "Rebuilding reader.py's samples" on hand-made logs, the
// incremental ticks, and every validation rule (each error naming file and line via assemble_day).
#include "streak/scene/day_assembler.hpp"

#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "scene_fixture.hpp"
#include "streak/scene/day_log.hpp"
#include "streak/scene/event_log.hpp"

namespace streak::scene {
namespace {

using ::testing::StartsWith;

constexpr NodeIndex kTable = 1;
constexpr NodeIndex kCabinet = 2;
constexpr NodeIndex kMug = 3;
constexpr NodeIndex kPlate = 4;
constexpr NodeIndex kCup = 5;

class DayAssemblerTest : public ::testing::Test {
 protected:
  // A DayLog from CSV body rows (header added), as the compact loader builds it.
  DayLog log_of(const std::string& rows, double first, double last) const {
    auto parsed = parse_event_log("day.csv", std::string(kEventLogHeader) + "\n" + rows);
    EXPECT_TRUE(parsed.ok()) << (parsed.ok() ? "" : parsed.error().message);
    DayLog log;
    log.first_time_min = first;
    log.last_time_min = last;
    log.observations = parsed->observations;
    log.source = "day.csv";
    log.origins = parsed->lines;
    return log;
  }
  Result<Day> assemble(const std::string& rows, double first, double last) const {
    return assemble_day(log_of(rows, first, last), vocabulary_, household_);
  }

  Vocabulary vocabulary_ = testing::tiny_vocabulary();
  HouseholdNodes household_ = testing::tiny_household(vocabulary_);
};

TEST_F(DayAssemblerTest, FirstTimeOffTheGridSkipsEarlierGridPoints) {
  // t0 = 365: grid 360 (skipped), 370 (previous only), 380, 390, 400 (< ceil(393) + 10).
  const auto sut = assemble(testing::tiny_first_rows("365.5") + "372,10,ON,2\n", 365.5, 393);
  ASSERT_TRUE(sut.ok()) << sut.error().message;
  ASSERT_EQ(sut->samples.size(), 3U);
  EXPECT_DOUBLE_EQ(sut->samples[0].time_min, 380.0);
  EXPECT_DOUBLE_EQ(sut->samples[2].time_min, 400.0);
  // The move at 372 shows first in the state at 380.
  EXPECT_EQ(sut->samples[0].before[kMug], kCabinet);
  EXPECT_EQ(sut->samples[0].after[kMug], kTable);
  EXPECT_EQ(sut->samples[1].before[kMug], kTable);
  EXPECT_EQ(sut->n_moves, 1);
  EXPECT_EQ(sut->first_state[kMug], kCabinet);
}

TEST_F(DayAssemblerTest, RowAtAGridTimeBelongsToThatGridPoint) {
  const auto sut = assemble(testing::tiny_first_rows("360") + "380,10,ON,2\n", 360, 385);
  ASSERT_TRUE(sut.ok()) << sut.error().message;
  // Grid 360 (previous), 370, 380, 390 (< 395).
  ASSERT_EQ(sut->samples.size(), 3U);
  EXPECT_EQ(sut->samples[0].after[kMug], kCabinet);  // 370
  EXPECT_DOUBLE_EQ(sut->samples[1].time_min, 380.0);
  EXPECT_EQ(sut->samples[1].before[kMug], kCabinet);
  EXPECT_EQ(sut->samples[1].after[kMug], kTable);
}

TEST_F(DayAssemblerTest, LastStateWithoutRowsExtendsTheGrid) {
  // The day ends at 431.2 with no row after 360: grid 360 .. 440 (< ceil(431.2) + 10 = 442).
  const auto sut = assemble(testing::tiny_first_rows("360"), 360, 431.2);
  ASSERT_TRUE(sut.ok()) << sut.error().message;
  ASSERT_EQ(sut->samples.size(), 8U);
  EXPECT_DOUBLE_EQ(sut->samples.back().time_min, 440.0);
  EXPECT_EQ(sut->n_moves, 0);
}

TEST_F(DayAssemblerTest, NodesTheHouseholdLacksStayAtTheirInitialParent) {
  const auto sut = assemble(testing::tiny_first_rows("360") + "365,11,ON,2\n", 360, 380);
  ASSERT_TRUE(sut.ok()) << sut.error().message;
  for (const Sample& sample : sut->samples) {
    EXPECT_EQ(sample.before[kCup], kCabinet);
    EXPECT_EQ(sample.after[kCup], kCabinet);
    EXPECT_EQ(sample.after[0], kNoParent);
    ASSERT_EQ(sample.after.size(), 6U);
  }
  EXPECT_EQ(sut->samples.back().after[kPlate], kTable);
}

TEST_F(DayAssemblerTest, AddReturnsOnlyGridPointsStrictlyBeforeTheRow) {
  DayAssembler sut(vocabulary_, household_, 361.0);
  const auto first = log_of(testing::tiny_first_rows("361"), 361, 361);
  for (const Observation& row : first.observations) {
    auto steps = sut.add(row);
    ASSERT_TRUE(steps.ok()) << steps.error().message;
    EXPECT_TRUE(steps->ticks.empty());
  }
  auto at_370 = sut.add(Observation{370.0, 10, Relation::kOn, 2});
  ASSERT_TRUE(at_370.ok()) << at_370.error().message;
  EXPECT_TRUE(at_370->ticks.empty());  // 370 is not final: more rows at 370 may follow
  auto at_391 = sut.add(Observation{391.0, 11, Relation::kOn, 2});
  ASSERT_TRUE(at_391.ok()) << at_391.error().message;
  ASSERT_EQ(at_391->ticks.size(), 3U);  // 370, 380, 390
  EXPECT_DOUBLE_EQ(at_391->ticks[0].time_min, 370.0);
  EXPECT_EQ(at_391->ticks[0].state[kMug], kTable);
  EXPECT_EQ(at_391->samples.size(), 2U);  // 370 only sets previous
  EXPECT_EQ(at_391->ticks[2].state[kPlate], kCabinet);
  EXPECT_EQ(sut.state()[kPlate], kTable);
  auto end = sut.finish(395.0);
  ASSERT_TRUE(end.ok()) << end.error().message;
  ASSERT_EQ(end->ticks.size(), 1U);  // 400 (< ceil(395) + 10)
  ASSERT_EQ(end->samples.size(), 1U);
  EXPECT_EQ(end->samples[0].before[kPlate], kCabinet);
  EXPECT_EQ(end->samples[0].after[kPlate], kTable);
  EXPECT_TRUE(sut.finished());
  EXPECT_FALSE(sut.add(Observation{400.0, 10, Relation::kOn, 3}).ok());
}

TEST_F(DayAssemblerTest, TimeGoingBackwardsNamesTheLine) {
  const auto sut =
      assemble(testing::tiny_first_rows("360") + "380,10,ON,2\n375,11,ON,2\n", 360, 400);
  ASSERT_FALSE(sut.ok());
  EXPECT_EQ(sut.error().code, ErrorCode::kValidation);
  EXPECT_THAT(sut.error().message, StartsWith("day.csv:7: time goes backwards"));
}

TEST_F(DayAssemblerTest, TimeBeyondADayNamesTheLine) {
  const auto sut = assemble(testing::tiny_first_rows("360") + "1e7,10,ON,2\n", 360, 1e7);
  ASSERT_FALSE(sut.ok());
  EXPECT_EQ(sut.error().code, ErrorCode::kValidation);
  EXPECT_THAT(sut.error().message,
              StartsWith("day.csv:6: time 10000000 is outside a day's [0, 2880] minutes"));
}

TEST_F(DayAssemblerTest, LastTimeBeyondADayIsRefusedWithoutEmittingTicks) {
  // What a forged DAY_END gives the graph service: no grid of a million ticks, an error.
  DayAssembler sut(vocabulary_, household_, 360.0);
  for (const double last : {1e7, std::nan(""), -1.0}) {
    const auto steps = sut.finish(last);
    ASSERT_FALSE(steps.ok()) << last;
    EXPECT_EQ(steps.error().code, ErrorCode::kValidation);
    EXPECT_THAT(steps.error().message, StartsWith("the day's last time"));
  }
  EXPECT_FALSE(sut.finished());
}

TEST_F(DayAssemblerTest, FirstTimeBeyondADayIsRefusedAtTheFirstRow) {
  DayAssembler sut(vocabulary_, household_, 1e9);
  const auto steps = sut.add(Observation{1e9, 2, Relation::kInside, 1});
  ASSERT_FALSE(steps.ok());
  EXPECT_THAT(steps.error().message, StartsWith("the day's first time 1000000000 is outside"));
}

TEST_F(DayAssemblerTest, UnknownObjectIdNamesTheLine) {
  const auto sut = assemble(testing::tiny_first_rows("360") + "380,99,ON,2\n", 360, 400);
  ASSERT_FALSE(sut.ok());
  EXPECT_THAT(sut.error().message, StartsWith("day.csv:6: unknown object id 99"));
}

TEST_F(DayAssemblerTest, ObjectTheHouseholdLacksIsUnknown) {
  const auto sut = assemble(testing::tiny_first_rows("360") + "380,12,ON,2\n", 360, 400);
  ASSERT_FALSE(sut.ok());
  EXPECT_THAT(sut.error().message,
              StartsWith("day.csv:6: unknown object id 12 (not a node of this household)"));
}

TEST_F(DayAssemblerTest, UnknownLocationIdNamesTheLine) {
  const auto sut = assemble(testing::tiny_first_rows("360") + "380,10,ON,77\n", 360, 400);
  ASSERT_FALSE(sut.ok());
  EXPECT_THAT(sut.error().message, StartsWith("day.csv:6: unknown location id 77"));
}

TEST_F(DayAssemblerTest, RoomGivenAParentNamesTheLine) {
  const auto sut = assemble("360,1,INSIDE,2\n" + testing::tiny_first_rows("360"), 360, 400);
  ASSERT_FALSE(sut.ok());
  EXPECT_THAT(sut.error().message, StartsWith("day.csv:2: room 1 (kitchen) given a parent"));
}

TEST_F(DayAssemblerTest, TwoParentsAtOneTimeNamesTheLine) {
  const auto sut =
      assemble(testing::tiny_first_rows("360") + "380,10,ON,2\n380,10,INSIDE,3\n", 360, 400);
  ASSERT_FALSE(sut.ok());
  EXPECT_THAT(sut.error().message,
              StartsWith("day.csv:7: node 10 (mug) given two parents at time 380"));
}

TEST_F(DayAssemblerTest, NodeWithoutParentAfterTheFirstRowsNamesTheLine) {
  // The plate (11) has no first row; the first later row (line 5) reveals it.
  const auto sut =
      assemble("360,2,INSIDE,1\n360,3,INSIDE,1\n360,10,INSIDE,3\n380,10,ON,2\n", 360, 400);
  ASSERT_FALSE(sut.ok());
  EXPECT_THAT(sut.error().message,
              StartsWith("day.csv:5: node 11 (plate) has no parent after the first rows"));
}

TEST_F(DayAssemblerTest, NodeWithoutParentInADayWithoutMovesFailsAtTheEnd) {
  const auto sut = assemble("360,2,INSIDE,1\n360,3,INSIDE,1\n360,10,INSIDE,3\n", 360, 400);
  ASSERT_FALSE(sut.ok());
  EXPECT_THAT(sut.error().message, StartsWith("day.csv: end of day: node 11 (plate)"));
}

TEST_F(DayAssemblerTest, RowBeforeTheFirstTimeFails) {
  const auto sut = assemble("350,2,INSIDE,1\n", 360, 400);
  ASSERT_FALSE(sut.ok());
  EXPECT_THAT(sut.error().message, StartsWith("day.csv:2: time 350 is before"));
}

TEST_F(DayAssemblerTest, DayEndingBeforeItsLastRowFails) {
  const auto sut = assemble(testing::tiny_first_rows("360") + "380,10,ON,2\n", 360, 370);
  ASSERT_FALSE(sut.ok());
  EXPECT_THAT(sut.error().message, StartsWith("day.csv: end of day: day ends at 370"));
}

TEST_F(DayAssemblerTest, AdvanceMakesTheGridPointsBeforeItFinal) {
  DayAssembler sut(vocabulary_, household_, 360.0);
  auto rows = parse_event_log(
      "day.csv", std::string(kEventLogHeader) + "\n" + testing::tiny_first_rows("360"));
  ASSERT_TRUE(rows.ok());
  for (const Observation& row : rows->observations) ASSERT_TRUE(sut.add(row).ok());
  auto advanced = sut.advance(395.0);  // live mode: the robot's clock is at 06:35
  ASSERT_TRUE(advanced.ok()) << advanced.error().message;
  ASSERT_EQ(advanced->ticks.size(), 4U);  // 360, 370, 380, 390
  EXPECT_DOUBLE_EQ(advanced->ticks.back().time_min, 390.0);
  EXPECT_EQ(advanced->samples.size(), 3U);
  // A row before that time is refused; one at it still belongs to the next grid point.
  auto late = sut.add(Observation{394.0, 10, Relation::kOn, 2});
  ASSERT_FALSE(late.ok());
  EXPECT_THAT(late.error().message, ::testing::HasSubstr("already complete"));
  auto on_time = sut.add(Observation{395.0, 10, Relation::kOn, 2});
  ASSERT_TRUE(on_time.ok()) << on_time.error().message;
  auto finished = sut.finish(405.0);
  ASSERT_TRUE(finished.ok());
  ASSERT_EQ(finished->samples.size(), 2U);  // 400 and 410 (< ceil(405) + 10)
  EXPECT_EQ(finished->samples[0].after[kMug], kTable);
}

TEST_F(DayAssemblerTest, AdvanceBeforeTheLastRowIsRefused) {
  DayAssembler sut(vocabulary_, household_, 360.0);
  auto rows = parse_event_log("day.csv", std::string(kEventLogHeader) + "\n" +
                                             testing::tiny_first_rows("360") + "380,10,ON,2\n");
  ASSERT_TRUE(rows.ok());
  for (const Observation& row : rows->observations) ASSERT_TRUE(sut.add(row).ok());
  EXPECT_EQ(sut.advance(370.0).error().code, ErrorCode::kValidation);
}

TEST_F(DayAssemblerTest, CustomDtChangesTheGrid) {
  const auto log = log_of(testing::tiny_first_rows("360"), 360, 400);
  const auto sut = assemble_day(log, vocabulary_, household_, 30.0);
  ASSERT_TRUE(sut.ok()) << sut.error().message;
  // Grid 360, 390, 420 (< 400 + 30).
  ASSERT_EQ(sut->samples.size(), 2U);
  EXPECT_DOUBLE_EQ(sut->samples[1].time_min, 420.0);
}

}  // namespace
}  // namespace streak::scene
