// SPDX-License-Identifier: Apache-2.0
// ScoreStore keeps what it was given: closed days' scores and the open day round-trip through a
// reopened file, a day stored again replaces its counts instead of adding a second copy, and a
// file that is not a score database is refused.
#include "streak/store/score_store.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "dds_test_support.hpp"
#include "streak/store/buffer_store.hpp"

namespace streak::store {
namespace {

using ::testing::HasSubstr;

constexpr std::int32_t kNodes = 6;
constexpr std::int32_t kL = 3;

eval::DayScore score_of(std::int32_t day, std::uint32_t version, std::int64_t base) {
  eval::DayScore score;
  score.day = {"household1", 1, scene::Split::kTest, day};
  score.model_version = version;
  score.n_ticks = base;
  for (std::int64_t k = 0; k < kL; ++k) {
    score.by_lookahead.push_back({base + k, base + 2 * k, 3, base % 5, 100 + k});
  }
  return score;
}

eval::ScoredTick tick_of(std::uint32_t tick) {
  eval::ScoredTick scored;
  scored.day = {"household1", 1, scene::Split::kTest, 4};
  scored.tick = tick;
  scored.time_min = 360.0 + 10.0 * tick;
  scored.state = {scene::kNoParent, 0, 0, 1, 2, static_cast<scene::NodeIndex>(1 + tick % 2)};
  scored.model_version = 2;
  if (tick % 2 == 0) scored.moves.push_back({4, 2, 1, 0.75F, 1});
  return scored;
}

void expect_same(const std::vector<eval::DayScore>& expected,
                 const std::vector<eval::DayScore>& actual) {
  ASSERT_EQ(expected.size(), actual.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    SCOPED_TRACE(i);
    EXPECT_EQ(expected[i].day.household, actual[i].day.household);
    EXPECT_EQ(expected[i].day.session, actual[i].day.session);
    EXPECT_EQ(expected[i].day.split, actual[i].day.split);
    EXPECT_EQ(expected[i].day.day, actual[i].day.day);
    EXPECT_EQ(expected[i].model_version, actual[i].model_version);
    EXPECT_EQ(expected[i].n_ticks, actual[i].n_ticks);
    EXPECT_EQ(expected[i].by_lookahead, actual[i].by_lookahead);
  }
}

class ScoreStoreTest : public ::testing::Test {
 protected:
  std::filesystem::path db() const { return dir_.path() / "scores.db"; }

  std::unique_ptr<ScoreStore> open_store() const {
    auto store = ScoreStore::open(db(), kNodes);
    EXPECT_TRUE(store.ok()) << store.error().message;
    return store.ok() ? std::move(*store) : nullptr;
  }

  testing::TempDir dir_;
};

TEST_F(ScoreStoreTest, ANewDatabaseHoldsNothing) {
  auto sut = open_store();
  ASSERT_TRUE(sut);
  EXPECT_TRUE(sut->day_scores()->empty());
  EXPECT_TRUE(sut->open_day()->pending.empty());
  EXPECT_EQ(*sut->next_seq(), 1u);
}

TEST_F(ScoreStoreTest, ClosedDaysAndTheOpenDayRoundTripThroughAReopenedFile) {
  const std::vector<eval::DayScore> closed = {score_of(2, 1, 40), score_of(3, 1, 7),
                                              score_of(3, 2, 9)};
  eval::OpenDay open;
  open.scored = {score_of(4, 2, 11)};
  open.scored[0].day.day = 4;
  for (std::uint32_t t = 5; t < 9; ++t) open.pending.push_back(tick_of(t));
  {
    auto sut = open_store();
    ASSERT_TRUE(sut);
    ASSERT_TRUE(sut->commit(closed, open, 77).ok());
  }
  auto sut = open_store();
  ASSERT_TRUE(sut);
  auto scores = sut->day_scores();
  ASSERT_TRUE(scores.ok()) << scores.error().message;
  expect_same(closed, *scores);
  auto reopened = sut->open_day();
  ASSERT_TRUE(reopened.ok()) << reopened.error().message;
  expect_same(open.scored, reopened->scored);
  ASSERT_EQ(reopened->pending.size(), open.pending.size());
  for (std::size_t i = 0; i < open.pending.size(); ++i) {
    SCOPED_TRACE(i);
    const eval::ScoredTick& a = open.pending[i];
    const eval::ScoredTick& b = reopened->pending[i];
    EXPECT_EQ(a.day.household, b.day.household);
    EXPECT_EQ(a.day.day, b.day.day);
    EXPECT_EQ(a.tick, b.tick);
    EXPECT_EQ(a.time_min, b.time_min);
    EXPECT_EQ(a.state, b.state);
    EXPECT_EQ(a.model_version, b.model_version);
    ASSERT_EQ(a.moves.size(), b.moves.size());
    for (std::size_t m = 0; m < a.moves.size(); ++m) {
      EXPECT_EQ(a.moves[m].node, b.moves[m].node);
      EXPECT_EQ(a.moves[m].from, b.moves[m].from);
      EXPECT_EQ(a.moves[m].to, b.moves[m].to);
      EXPECT_EQ(a.moves[m].probability, b.moves[m].probability);
      EXPECT_EQ(a.moves[m].step, b.moves[m].step);
    }
  }
  EXPECT_EQ(*sut->next_seq(), 77u);
}

TEST_F(ScoreStoreTest, ADayStoredAgainReplacesItsCountsAndTheOpenDayIsReplaced) {
  auto sut = open_store();
  ASSERT_TRUE(sut);
  eval::OpenDay open;
  open.pending = {tick_of(1), tick_of(2)};
  ASSERT_TRUE(sut->commit(std::vector{score_of(2, 1, 40)}, open, 10).ok());
  // A restart scores day 2 again (a crash before its close was recorded as answered).
  const eval::DayScore again = score_of(2, 1, 41);
  ASSERT_TRUE(sut->commit(std::vector{again}, eval::OpenDay{}, 12).ok());
  auto scores = sut->day_scores();
  ASSERT_TRUE(scores.ok()) << scores.error().message;
  expect_same({again}, *scores);
  EXPECT_TRUE(sut->open_day()->pending.empty());
  EXPECT_EQ(*sut->next_seq(), 12u);
}

TEST_F(ScoreStoreTest, ABufferDatabaseIsRefused) {
  ASSERT_TRUE(BufferStore::open(db(), kNodes).ok());
  // A buffer database has a schema_info table too: its tables tell it apart.
  auto refused = ScoreStore::open(db(), kNodes);
  ASSERT_FALSE(refused.ok());
  EXPECT_THAT(refused.error().message,
              HasSubstr("scores.db: an SQLite database, but not a score database (no day_scores "
                        "table); give --scores a path of its own"));
}

TEST_F(ScoreStoreTest, AStoredStateOfAnotherLengthIsAnError) {
  {
    auto sut = open_store();
    ASSERT_TRUE(sut);
    eval::OpenDay open;
    open.pending = {tick_of(1)};
    ASSERT_TRUE(sut->commit({}, open, 2).ok());
  }
  auto sut = ScoreStore::open(db(), kNodes + 1);
  ASSERT_TRUE(sut.ok()) << sut.error().message;
  auto loaded = (*sut)->open_day();
  ASSERT_FALSE(loaded.ok());
  EXPECT_THAT(loaded.error().message, HasSubstr("state has 6 entries, expected N = 7"));
}

}  // namespace
}  // namespace streak::store
