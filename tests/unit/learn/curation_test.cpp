// SPDX-License-Identifier: Apache-2.0
// Curation: the ranking picks the samples nearest the session's mean feature (hand-made
// features), ties keep sample order; the in-memory store; the rebuild with a real model keeps
// each session's quota, shrinks older sessions from their previous kept set and records weight
// and rank.
#include "streak/learn/curation.hpp"

#include <algorithm>
#include <set>

#include <gtest/gtest.h>

#include "learn_fixture.hpp"
#include "streak/learn/memory_store.hpp"

namespace streak::learn {
namespace {

class RankByCentroidTest : public ::testing::Test {};

TEST_F(RankByCentroidTest, RanksSamplesByDistanceToTheMeanFeature) {
  // 2 x 5 features; mean = (2, 0). Distances: 0, 1, 3, 2, 4 (approximately by column).
  Eigen::MatrixXf features(2, 5);
  // clang-format off
  features << 2, 3, 5, 0, -2,
              0, 0, 0, 0, 0;
  // clang-format on
  // mean x = (2 + 3 + 5 + 0 - 2) / 5 = 1.6.
  const std::vector<std::int32_t> sut = rank_by_centroid(features);
  // |x - 1.6|: 0.4, 1.4, 3.4, 1.6, 3.6.
  EXPECT_EQ(sut, (std::vector<std::int32_t>{0, 1, 3, 2, 4}));
}

TEST_F(RankByCentroidTest, EqualDistancesKeepSampleOrder) {
  Eigen::MatrixXf features(1, 4);
  features << 1, -1, -1, 1;  // mean 0, every distance 1
  EXPECT_EQ(rank_by_centroid(features), (std::vector<std::int32_t>{0, 1, 2, 3}));
}

TEST_F(RankByCentroidTest, UsesEveryFeatureDimension) {
  Eigen::MatrixXf features(3, 3);
  // clang-format off
  features << 0, 0, 0,
              0, 0, 3,
              1, -1, 0;
  // clang-format on
  // mean (0, 1, 0): squared distances 2, 2, 4.
  EXPECT_EQ(rank_by_centroid(features), (std::vector<std::int32_t>{0, 1, 2}));
}

class InMemoryStoreTest : public ::testing::Test {
 protected:
  static MemorySample sample(std::int32_t session, std::int32_t day, std::int32_t index) {
    return MemorySample{SampleKey{session, day, index}, 0.1, 0, scene::Sample{}};
  }
  InMemoryStore sut;
};

TEST_F(InMemoryStoreTest, HoldsSessionsInKeyOrder) {
  ASSERT_TRUE(sut.replace_session({1, 10}, {sample(1, 0, 5), sample(1, 0, 2)}).ok());
  ASSERT_TRUE(sut.replace_session({0, 20}, {sample(0, 1, 0)}).ok());
  const auto sessions = sut.list_sessions();
  ASSERT_TRUE(sessions.ok());
  ASSERT_EQ(sessions->size(), 2u);
  EXPECT_EQ((*sessions)[0].session, 0);
  EXPECT_EQ((*sessions)[1].n_source, 10);
  const auto one = sut.load_session(1);
  ASSERT_TRUE(one.ok());
  EXPECT_EQ((*one)[0].key.index, 2);
  EXPECT_EQ(load_all(sut)->size(), 3u);
}

TEST_F(InMemoryStoreTest, RejectsSamplesOfAnotherSessionAndUnknownSessions) {
  EXPECT_EQ(sut.replace_session({0, 5}, {sample(1, 0, 0)}).error().code, ErrorCode::kValidation);
  EXPECT_EQ(sut.load_session(3).error().code, ErrorCode::kState);
}

class BufferCuratorTest : public ::testing::Test {
 protected:
  BufferCuratorTest() : model_(testing::tiny_mask(), 3), sessions_(testing::tiny_sessions()) {}
  model::Gtm<float> model_;
  std::vector<std::vector<SessionSample>> sessions_;
  InMemoryStore store_;
};

TEST_F(BufferCuratorTest, KeepsTheQuotaOfTheSamplesNearestTheMeanFeature) {
  BufferCurator sut(store_, BufferConfig{.beta = 4.0});
  const auto report = sut.rebuild(model_, 0, sessions_[0]);
  ASSERT_TRUE(report.ok()) << report.error().message;
  const auto n = static_cast<std::int64_t>(sessions_[0].size());
  EXPECT_EQ(report->n_kept, n / 4);
  const auto kept = store_.load_session(0);
  ASSERT_TRUE(kept.ok());
  ASSERT_EQ(static_cast<std::int64_t>(kept->size()), n / 4);

  // The kept set is exactly the first n/4 of the ranking by distance to the session's mean.
  const std::vector<std::int32_t> order =
      rank_by_centroid(sample_features(model_, std::span<const SessionSample>(sessions_[0])));
  std::set<std::int32_t> expected_index;
  for (std::int64_t r = 0; r < n / 4; ++r) {
    expected_index.insert(order[static_cast<std::size_t>(r)]);
  }
  std::set<std::int32_t> ranks;
  for (const MemorySample& m : *kept) {
    const auto position = std::find_if(sessions_[0].begin(), sessions_[0].end(),
                                       [&](const SessionSample& s) { return s.key == m.key; }) -
                          sessions_[0].begin();
    EXPECT_TRUE(expected_index.count(static_cast<std::int32_t>(position))) << position;
    EXPECT_DOUBLE_EQ(m.weight, 0.25);
    EXPECT_EQ(m.sample.before, sessions_[0][static_cast<std::size_t>(position)].sample->before);
    ranks.insert(m.rank);
  }
  EXPECT_EQ(static_cast<std::int64_t>(ranks.size()), n / 4);
  EXPECT_EQ(*ranks.rbegin(), n / 4 - 1);
}

TEST_F(BufferCuratorTest, OlderSessionsShrinkFromTheirPreviousKeptSet) {
  BufferCurator sut(store_, BufferConfig{.beta = 4.0});
  ASSERT_TRUE(sut.rebuild(model_, 0, sessions_[0]).ok());
  const auto first = store_.load_session(0);
  model_.params().array() += 0.01f;  // "the current model" changed
  const auto report = sut.rebuild(model_, 1, sessions_[1]);
  ASSERT_TRUE(report.ok());
  ASSERT_EQ(report->sessions.size(), 2u);
  const auto n0 = static_cast<std::int64_t>(sessions_[0].size());
  EXPECT_EQ(report->sessions[0].n_candidates, n0 / 4);
  EXPECT_EQ(report->sessions[0].n_kept, n0 / 8);
  EXPECT_EQ(report->sessions[1].n_kept, static_cast<std::int64_t>(sessions_[1].size()) / 4);
  std::set<SampleKey> previous;
  for (const MemorySample& m : *first) previous.insert(m.key);
  const auto second = store_.load_session(0);
  ASSERT_TRUE(second.ok());
  for (const MemorySample& m : *second) {
    EXPECT_TRUE(previous.count(m.key));
    EXPECT_DOUBLE_EQ(m.weight, 1.0 / 8.0);
  }
}

TEST_F(BufferCuratorTest, RefusesToRebuildAnOlderSession) {
  BufferCurator sut(store_, BufferConfig{});
  ASSERT_TRUE(sut.rebuild(model_, 1, sessions_[1]).ok());
  EXPECT_EQ(sut.rebuild(model_, 0, sessions_[0]).error().code, ErrorCode::kState);
}

}  // namespace
}  // namespace streak::learn
