// SPDX-License-Identifier: Apache-2.0
// What streak-launch shows of the online scores: one table row per day in the order scored, with
// a day's model versions summed, a republished score not counted twice, and the plot's data and
// its version marks.
#include "score_report.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace streak::launch {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

// A day score whose lookahead 0 has the given moved counts (correct, wrong, missed) and 90
// unmoved correct, 10 unmoved wrong.
msg::DayScore score_of(const std::string& household, std::int32_t day, std::uint32_t version,
                       std::uint32_t n_ticks, std::uint64_t correct, std::uint64_t wrong,
                       std::uint64_t missed) {
  msg::OutcomeCounts first;
  first.n_moved_correct(correct);
  first.n_moved_wrong(wrong);
  first.n_moved_missed(missed);
  first.n_unmoved_wrong(10);
  first.n_unmoved_correct(90);
  msg::DayScore score;
  score.household(household);
  score.split(1);
  score.day(day);
  score.model_version(version);
  score.n_ticks(n_ticks);
  score.by_lookahead({first, msg::OutcomeCounts{}});
  return score;
}

TEST(ScoreReportTest, OneRowPerDayInTheOrderScoredWithItsVersionsSummed) {
  ScoreReport sut;
  sut.add(score_of("household1", 0, 2, 100, 1, 1, 2));
  sut.add(score_of("household0", 3, 1, 40, 2, 0, 2));
  sut.add(score_of("household0", 3, 2, 60, 2, 0, 4));
  EXPECT_EQ(sut.n_days(), 2u);
  const std::string table = sut.table();
  EXPECT_THAT(table, HasSubstr("| test 0 | household1 | v2 | 100 | 25.0 | 25.0 | 50.0 | 90.0 |"));
  // Day 3: 4 correct of 10 moved, 0 wrong, 6 missed; 180 of 200 unmoved correct.
  EXPECT_THAT(table, HasSubstr("| test 3 | household0 | v1,v2 | 100 | 40.0 | 0.0 | 60.0 | 90.0 |"));
  EXPECT_LT(table.find("household1"), table.find("household0"));
}

TEST(ScoreReportTest, AScoreReceivedAgainReplacesTheFirstCopy) {
  ScoreReport sut;
  sut.add(score_of("household0", 3, 1, 40, 2, 0, 2));
  sut.add(score_of("household0", 3, 1, 40, 2, 0, 2));  // a restarted predictor's
  EXPECT_EQ(sut.n_days(), 1u);
  EXPECT_THAT(sut.table(), HasSubstr("| test 3 | household0 | v1 | 40 | 50.0 |"));
  EXPECT_THAT(sut.table(), Not(HasSubstr("v1,v1")));
}

TEST(ScoreReportTest, ThePlotMarksEachNewModelVersion) {
  ScoreReport sut;
  sut.add(score_of("household0", 0, 1, 40, 1, 0, 3));
  sut.add(score_of("household0", 1, 1, 40, 2, 0, 2));
  sut.add(score_of("household1", 0, 2, 10, 1, 0, 0));
  sut.add(score_of("household1", 0, 3, 30, 0, 0, 2));  // v3 answered most of the day
  EXPECT_EQ(sut.plot_data(),
            "# run day, Moved Correct % at lookahead 0, model version, household day\n"
            "0 25.0000 1 household0_test0\n"
            "1 50.0000 1 household0_test1\n"
            "2 33.3333 3 household1_test0\n");
  const std::string script = sut.plot_script();
  EXPECT_THAT(script, HasSubstr("set label 'v1' at -0.4,graph 0.96"));
  EXPECT_THAT(script, HasSubstr("set label 'v3' at 1.6,graph 0.96"));
  EXPECT_THAT(script, Not(HasSubstr("'v2'")));
  EXPECT_THAT(script, HasSubstr("plot 'day_scores.dat' using 1:2:3"));
}

TEST(ScoreReportTest, ALiveDayIsADayNotATrainingDay) {
  ScoreReport sut;
  sut.add(score_of("household0", 3, 1, 40, 2, 0, 2));
  EXPECT_THAT(sut.table(true), HasSubstr("| day 3 | household0 | v1 | 40 | 50.0 |"));
  EXPECT_THAT(sut.plot_data(true), HasSubstr("household0_day3"));
}

TEST(ScoreReportTest, AnEmptyRunSaysSo) { EXPECT_EQ(ScoreReport().table(), "no day scored\n"); }

}  // namespace
}  // namespace streak::launch
