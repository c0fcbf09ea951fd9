// SPDX-License-Identifier: Apache-2.0
// Training orders: finetuned is the stream order, STREAK interleaves the replay samples at the
// documented positions, joint is a seeded permutation of the union (reproducible, new every
// epoch or repeated), and the hand-rolled shuffle is pinned to known values so that it stays
// the same with every standard library.
#include "streak/learn/training_order.hpp"

#include <algorithm>
#include <set>

#include <gtest/gtest.h>

namespace streak::learn {
namespace {

std::vector<SessionSample> keys(std::int32_t session, std::int32_t n) {
  std::vector<SessionSample> samples;
  for (std::int32_t i = 0; i < n; ++i)
    samples.push_back(SessionSample{{session, i / 10, i % 10}, nullptr});
  return samples;
}

// "N" for a sample of new_session, "R" otherwise.
std::string pattern(const std::vector<SessionSample>& order, std::int32_t new_session) {
  std::string text;
  for (const auto& s : order) text += s.key.session == new_session ? 'N' : 'R';
  return text;
}

class TrainingOrderTest : public ::testing::Test {};

TEST_F(TrainingOrderTest, FinetunedIsTheStreamOrderEveryEpoch) {
  const auto fresh = keys(2, 7);
  TrainingOrder sut =
      build_training_order({.strategy = Strategy::kFinetuned, .new_samples = fresh});
  for (std::int32_t epoch = 0; epoch < 3; ++epoch) {
    const auto& order = sut.epoch(epoch);
    ASSERT_EQ(order.size(), 7u);
    for (std::size_t i = 0; i < order.size(); ++i) EXPECT_EQ(order[i].key, fresh[i].key);
  }
}

TEST_F(TrainingOrderTest, StreakInterleavesReplayEvenlyAtTheDocumentedPositions) {
  const auto fresh = keys(2, 4);
  const auto replay = keys(0, 1);
  EXPECT_EQ(pattern(interleave_evenly(fresh, replay), 2), "NNRNN");
  EXPECT_EQ(pattern(interleave_evenly(keys(2, 9), keys(0, 2)), 2), "NNNRNNNRNNN");
  EXPECT_EQ(pattern(interleave_evenly(keys(2, 2), keys(0, 3)), 2), "RNRRN");
  EXPECT_EQ(pattern(interleave_evenly(keys(2, 3), {}), 2), "NNN");
}

TEST_F(TrainingOrderTest, StreakKeepsStreamOrderAndSortsReplayOldestSessionFirst) {
  const auto fresh = keys(2, 10);
  std::vector<SessionSample> replay = keys(1, 2);
  const auto older = keys(0, 2);
  replay.insert(replay.end(), older.begin(), older.end());  // given newest first
  TrainingOrder sut =
      build_training_order({.strategy = Strategy::kStreak, .new_samples = fresh, .replay = replay});
  const auto& order = sut.epoch(0);
  ASSERT_EQ(order.size(), 14u);
  std::vector<SampleKey> seen_new, seen_replay;
  for (const auto& s : order) (s.key.session == 2 ? seen_new : seen_replay).push_back(s.key);
  EXPECT_TRUE(std::is_sorted(seen_new.begin(), seen_new.end()));
  EXPECT_TRUE(std::is_sorted(seen_replay.begin(), seen_replay.end()));
  EXPECT_EQ(seen_replay.front().session, 0);
  EXPECT_EQ(pattern(order, 2), "NNRNNRNNRNNRNN");
  EXPECT_EQ(&sut.epoch(1), &sut.epoch(1));
  EXPECT_EQ(pattern(sut.epoch(5), 2), "NNRNNRNNRNNRNN");
}

TEST_F(TrainingOrderTest, JointIsASeededPermutationOfTheUnion) {
  const auto fresh = keys(1, 30);
  const auto history = keys(0, 20);
  const TrainingOrderInput input{
      .strategy = Strategy::kJoint, .new_samples = fresh, .history = history, .seed = 42};
  TrainingOrder sut = build_training_order(input);
  TrainingOrder twin = build_training_order(input);
  TrainingOrderInput other_input = input;
  other_input.seed = 43;
  TrainingOrder other = build_training_order(other_input);

  const auto epoch0 = sut.epoch(0);
  ASSERT_EQ(epoch0.size(), 50u);
  std::set<SampleKey> unique;
  for (const auto& s : epoch0) unique.insert(s.key);
  EXPECT_EQ(unique.size(), 50u);
  EXPECT_TRUE(std::is_sorted(sut.samples().begin(), sut.samples().end(),
                             [](const auto& a, const auto& b) { return a.key < b.key; }));
  auto same = [](const std::vector<SessionSample>& a, const std::vector<SessionSample>& b) {
    return std::equal(a.begin(), a.end(), b.begin(), b.end(),
                      [](const auto& x, const auto& y) { return x.key == y.key; });
  };
  EXPECT_TRUE(same(epoch0, twin.epoch(0)));
  EXPECT_FALSE(same(epoch0, other.epoch(0)));
  EXPECT_FALSE(same(epoch0, sut.samples()));
  const auto epoch1 = sut.epoch(1);
  EXPECT_FALSE(same(epoch0, epoch1));        // reshuffled every epoch by default
  EXPECT_TRUE(same(epoch1, twin.epoch(1)));  // still reproducible
}

TEST_F(TrainingOrderTest, JointShuffleOnceRepeatsTheFirstPermutation) {
  const auto fresh = keys(0, 25);
  TrainingOrder sut = build_training_order({.strategy = Strategy::kJoint,
                                            .new_samples = fresh,
                                            .seed = 7,
                                            .joint_shuffle = JointShuffle::kOnce});
  const auto epoch0 = sut.epoch(0);
  const auto epoch1 = sut.epoch(1);
  for (std::size_t i = 0; i < epoch0.size(); ++i) EXPECT_EQ(epoch0[i].key, epoch1[i].key);
}

TEST_F(TrainingOrderTest, HandRolledShuffleIsPinned) {
  // mt19937_64 is specified by the standard; uniform_below and Fisher-Yates are ours, so these
  // values hold with every standard library.
  std::mt19937_64 rng(1);
  EXPECT_EQ(uniform_below(rng, 10), 8u);  // 2469588189546311528 % 10
  std::vector<SessionSample> samples = keys(0, 8);
  std::mt19937_64 shuffle_rng(1);
  shuffle_in_place(samples, shuffle_rng);
  std::vector<std::int32_t> indices;
  for (const auto& s : samples) indices.push_back(s.key.index + 10 * s.key.day);
  EXPECT_EQ(indices, (std::vector<std::int32_t>{4, 6, 3, 5, 1, 7, 2, 0}));
}

TEST_F(TrainingOrderTest, UniformBelowStaysInRangeAndCoversIt) {
  std::mt19937_64 rng(9);
  std::set<std::uint64_t> seen;
  for (int i = 0; i < 2000; ++i) {
    const std::uint64_t v = uniform_below(rng, 7);
    ASSERT_LT(v, 7u);
    seen.insert(v);
  }
  EXPECT_EQ(seen.size(), 7u);
  EXPECT_EQ(uniform_below(rng, 1), 0u);
}

TEST_F(TrainingOrderTest, StrategyNamesParse) {
  EXPECT_EQ(*parse_strategy("complete"), Strategy::kJoint);
  EXPECT_EQ(*parse_strategy("streak"), Strategy::kStreak);
  EXPECT_FALSE(parse_strategy("ewc").ok());
  EXPECT_STREQ(strategy_name(Strategy::kFinetuned), "finetuned");
}

}  // namespace
}  // namespace streak::learn
