// SPDX-License-Identifier: Apache-2.0
// Event-log and days.csv parsing: good rows, and every syntax error naming its file and line.
#include "streak/scene/event_log.hpp"

#include <sys/stat.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "scene_fixture.hpp"
#include "streak/scene/dataset.hpp"
#include "streak/scene/limits.hpp"
#include "streak/scene/synthetic.hpp"

namespace streak::scene {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

class EventLogTest : public ::testing::Test {
 protected:
  static Result<EventLog> parse(const std::string& text) {
    return parse_event_log("day.csv", text);
  }
  static const std::string header_;
  testing::ScratchDir scratch_;
};

const std::string EventLogTest::header_ = "time_min,object_id,relation,location_id\n";

TEST_F(EventLogTest, ParsesRowsWithTheirLines) {
  const auto sut = parse(header_ + "370.96213657268095,16,INSIDE,1\r\n400,1021,ON,198\n");
  ASSERT_TRUE(sut.ok()) << sut.error().message;
  ASSERT_EQ(sut->observations.size(), 2U);
  EXPECT_DOUBLE_EQ(sut->observations[0].time_min, 370.96213657268095);
  EXPECT_EQ(sut->observations[0].object_id, 16);
  EXPECT_EQ(sut->observations[0].relation, Relation::kInside);
  EXPECT_EQ(sut->observations[1].relation, Relation::kOn);
  EXPECT_EQ(sut->observations[1].location_id, 198);
  EXPECT_EQ(sut->lines, (std::vector<std::int32_t>{2, 3}));
}

TEST_F(EventLogTest, AcceptsACompleteLastLineWithoutNewline) {
  const auto sut = parse(header_ + "400,10,ON,2");
  ASSERT_TRUE(sut.ok()) << sut.error().message;
  EXPECT_EQ(sut->observations.size(), 1U);
}

TEST_F(EventLogTest, EmptyFileFails) {
  const auto sut = parse("");
  ASSERT_FALSE(sut.ok());
  EXPECT_EQ(sut.error().code, ErrorCode::kParse);
  EXPECT_THAT(sut.error().message, StartsWith("day.csv:1: empty file"));
}

TEST_F(EventLogTest, MissingHeaderFails) {
  const auto sut = parse("400,10,ON,2\n");
  ASSERT_FALSE(sut.ok());
  EXPECT_THAT(sut.error().message, StartsWith("day.csv:1: expected header"));
}

TEST_F(EventLogTest, WrongColumnCountNamesTheLine) {
  const auto sut = parse(header_ + "400,10,ON,2\n410,10,ON\n");
  ASSERT_FALSE(sut.ok());
  EXPECT_THAT(sut.error().message, StartsWith("day.csv:3: expected 4 columns, got 3"));
}

TEST_F(EventLogTest, TooManyColumnsFails) {
  const auto sut = parse(header_ + "400,10,ON,2,7\n");
  ASSERT_FALSE(sut.ok());
  EXPECT_THAT(sut.error().message, StartsWith("day.csv:2: expected 4 columns, got 5"));
}

TEST_F(EventLogTest, TruncatedLastLineFails) {
  const auto sut = parse(header_ + "400,10,ON,2\n410,10");
  ASSERT_FALSE(sut.ok());
  EXPECT_EQ(sut.error().code, ErrorCode::kParse);
  EXPECT_THAT(sut.error().message, StartsWith("day.csv:3: truncated last line"));
}

TEST_F(EventLogTest, NonNumericTimeNamesTheColumn) {
  const auto sut = parse(header_ + "4o0,10,ON,2\n");
  ASSERT_FALSE(sut.ok());
  EXPECT_THAT(sut.error().message, StartsWith("day.csv:2: column time_min: '4o0'"));
}

TEST_F(EventLogTest, NonNumericIdNamesTheColumn) {
  const auto sut = parse(header_ + "400,10,ON,\n");
  ASSERT_FALSE(sut.ok());
  EXPECT_THAT(sut.error().message, StartsWith("day.csv:2: column location_id"));
}

TEST_F(EventLogTest, UnknownRelationFails) {
  for (const char* relation : {"CLOSE", "NONE", "inside"}) {
    const auto sut = parse(header_ + "400,10," + relation + ",2\n");
    ASSERT_FALSE(sut.ok()) << relation;
    EXPECT_THAT(sut.error().message, StartsWith("day.csv:2: unknown relation"));
  }
}

TEST_F(EventLogTest, BlankLineInsideTheFileFails) {
  const auto sut = parse(header_ + "400,10,ON,2\n\n410,10,ON,3\n");
  ASSERT_FALSE(sut.ok());
  EXPECT_THAT(sut.error().message, StartsWith("day.csv:3: blank line"));
}

TEST_F(EventLogTest, AFifoIsRefusedWithoutBlocking) {
  // Opening a FIFO for reading blocks until a writer comes; the check comes first.
  const auto path = scratch_.path() / "000.csv";
  ASSERT_EQ(::mkfifo(path.c_str(), 0600), 0);
  const auto sut = read_event_log(path);
  ASSERT_FALSE(sut.ok());
  EXPECT_EQ(sut.error().code, ErrorCode::kIo);
  EXPECT_THAT(sut.error().message, HasSubstr("000.csv: not a regular file"));
}

TEST_F(EventLogTest, MalformedRowsAreSkippedAndListedWhenAsked) {
  const std::string text = std::string(kEventLogHeader) +
                           "\n360,2,INSIDE,1\ngarbage\n370,x,ON,2\n380,3,NEAR,1\n390,3,ON,2\n400,3";
  const auto strict = parse_event_log("day.csv", text);
  ASSERT_FALSE(strict.ok());
  EXPECT_THAT(strict.error().message, HasSubstr("day.csv:3: expected 4 columns, got 1"));

  const auto sut = parse_event_log("day.csv", text, BadRows::kSkip);
  ASSERT_TRUE(sut.ok()) << sut.error().message;
  ASSERT_EQ(sut->observations.size(), 2U);
  EXPECT_EQ(sut->lines, (std::vector<std::int32_t>{2, 6}));
  ASSERT_EQ(sut->skipped.size(), 4U);
  EXPECT_EQ(sut->skipped[0], "day.csv:3: expected 4 columns, got 1");
  EXPECT_EQ(sut->skipped[1], "day.csv:4: column object_id: 'x' is not an integer");
  EXPECT_THAT(sut->skipped[2], HasSubstr("day.csv:5: unknown relation 'NEAR'"));
  EXPECT_EQ(sut->skipped[3],
            "day.csv:7: truncated last line (no trailing newline, 2 of 4 columns)");
}

TEST_F(EventLogTest, AFileOfJunkLinesIsRefusedAtTheSkippedRowLimit) {
  std::string text = std::string(kEventLogHeader) + "\n360,2,INSIDE,1\n";
  for (std::size_t k = 0; k < kMaxSkippedRows; ++k) text += "x\n";
  const auto kept = parse_event_log("day.csv", text, BadRows::kSkip);
  ASSERT_TRUE(kept.ok()) << kept.error().message;
  EXPECT_EQ(kept->skipped.size(), kMaxSkippedRows);

  const auto sut = parse_event_log("day.csv", text + "x\n", BadRows::kSkip);
  ASSERT_FALSE(sut.ok());
  EXPECT_EQ(sut.error().code, ErrorCode::kParse);
  EXPECT_EQ(sut.error().message,
            "day.csv: more than 1000 malformed rows (the first: day.csv:3: expected 4 columns, "
            "got 1)");
}

// Bad days, not bad households: read with kSkip, a day file past the limit is left out with its
// reason and the household's other days are read; read strictly it fails the household.
TEST_F(EventLogTest, AnUnreadableDayIsLeftOutAloneWhenSkipping) {
  SyntheticConfig config;
  config.n_households = 1;
  config.n_train_days = 3;
  config.n_test_days = 1;
  ASSERT_TRUE(write_synthetic_dataset(scratch_.path(), config).ok());
  std::string junk = std::string(kEventLogHeader) + "\n";
  for (std::size_t k = 0; k <= kMaxSkippedRows; ++k) junk += "x\n";
  std::ofstream(scratch_.path() / "household0" / "train" / "001.csv") << junk;
  auto source = DatasetSource::open(scratch_.path());
  ASSERT_TRUE(source.ok()) << source.error().message;
  auto nodes = source->household_nodes("household0");
  ASSERT_TRUE(nodes.ok()) << nodes.error().message;

  auto logs = source->day_logs("household0", *nodes, BadRows::kSkip);
  ASSERT_TRUE(logs.ok()) << logs.error().message;
  ASSERT_EQ(logs->size(), 4U);
  EXPECT_THAT((*logs)[1].unreadable, HasSubstr("more than 1000 malformed rows"));
  EXPECT_TRUE((*logs)[1].observations.empty());
  for (const std::size_t k : {std::size_t{0}, std::size_t{2}, std::size_t{3}}) {
    EXPECT_TRUE((*logs)[k].unreadable.empty()) << k;
    EXPECT_FALSE((*logs)[k].observations.empty()) << k;
  }
  EXPECT_FALSE(source->day_logs("household0", *nodes, BadRows::kFail).ok());
}

TEST_F(EventLogTest, MissingFileIsAnIoError) {
  const auto sut = read_event_log("/nonexistent/streak/000.csv");
  ASSERT_FALSE(sut.ok());
  EXPECT_EQ(sut.error().code, ErrorCode::kIo);
  EXPECT_THAT(sut.error().message, HasSubstr("/nonexistent/streak/000.csv"));
}

class DayRecordsTest : public ::testing::Test {
 protected:
  testing::ScratchDir scratch_;
};

TEST_F(DayRecordsTest, ReadsDaysCsv) {
  const auto path = scratch_.write("days.csv", std::string(kDaysHeader) +
                                                   "\ntrain,000,370.5,1464.25,178,109,67,30\n"
                                                   "test,003,360,1400,10,105,5,2\n");
  const auto sut = read_day_records(path);
  ASSERT_TRUE(sut.ok()) << sut.error().message;
  ASSERT_EQ(sut->size(), 2U);
  EXPECT_EQ((*sut)[0].split, Split::kTrain);
  EXPECT_DOUBLE_EQ((*sut)[0].last_time_min, 1464.25);
  EXPECT_EQ((*sut)[0].n_samples, 109);
  EXPECT_EQ((*sut)[1].split, Split::kTest);
  EXPECT_EQ((*sut)[1].index, 3);
  EXPECT_EQ((*sut)[1].line, 3);
}

TEST_F(DayRecordsTest, UnknownSplitNamesTheLine) {
  const auto path =
      scratch_.write("days.csv", std::string(kDaysHeader) + "\nvalid,000,370,1464,1,1,1,1\n");
  const auto sut = read_day_records(path);
  ASSERT_FALSE(sut.ok());
  EXPECT_THAT(sut.error().message, HasSubstr("days.csv:2: unknown split 'valid'"));
}

TEST_F(DayRecordsTest, TimeBeyondADayNamesTheLineBeforeAnythingIsAllocated) {
  // A last time of 1e9 minutes once made the loader build a grid of 1e8 ticks (std::bad_alloc).
  const auto path = scratch_.write("days.csv", std::string(kDaysHeader) +
                                                   "\ntrain,000,370,1464,1,1,1,1\n"
                                                   "train,001,370,1e9,1,1,1,1\n");
  const auto sut = read_day_records(path);
  ASSERT_FALSE(sut.ok());
  EXPECT_EQ(sut.error().code, ErrorCode::kValidation);
  EXPECT_THAT(
      sut.error().message,
      HasSubstr("days.csv:3: last_time_min 1000000000 is outside a day's [0, 2880] minutes"));
}

TEST_F(DayRecordsTest, NegativeOrNanFirstTimeIsRefused) {
  const std::pair<const char*, const char*> cases[] = {
      {"-5", "days.csv:2: first_time_min -5 is outside a day's [0, 2880] minutes"},
      {"nan", "days.csv:2: column first_time_min: 'nan' is not a number"}};
  for (const auto& [first, reason] : cases) {
    const auto path = scratch_.write(
        "days.csv", std::string(kDaysHeader) + "\ntrain,000," + first + ",1464,1,1,1,1\n");
    const auto sut = read_day_records(path);
    ASSERT_FALSE(sut.ok()) << first;
    EXPECT_THAT(sut.error().message, HasSubstr(reason)) << first;
  }
}

}  // namespace
}  // namespace streak::scene
