// SPDX-License-Identifier: Apache-2.0
// The buffer's selection rules: the proportional allocation is exact, standardising scales every
// dimension to unit spread, class-mean shares the quota by move class, stratified keeps every
// hour of the day in proportion (the buffer covers the day), random is a seeded subset, and the
// curator applies the configured rule.
#include "streak/learn/selection.hpp"

#include <cmath>
#include <map>
#include <numeric>
#include <set>

#include <gtest/gtest.h>

#include "learn_fixture.hpp"
#include "streak/learn/curation.hpp"
#include "streak/learn/memory_store.hpp"

namespace streak::learn {
namespace {

std::vector<const scene::Sample*> pointers(const std::vector<SessionSample>& session) {
  std::vector<const scene::Sample*> samples;
  for (const SessionSample& s : session) samples.push_back(s.sample);
  return samples;
}

std::int32_t hour_of(const scene::Sample& sample) {
  return static_cast<std::int32_t>(std::fmod(sample.time_min, 1440.0) / 60.0);
}

TEST(AllocateQuotaTest, ProportionalWithLargestRemaindersAndNeverMoreThanAGroupHolds) {
  const std::vector<std::int64_t> sizes = {50, 30, 20};
  EXPECT_EQ(allocate_quota(sizes, 10), (std::vector<std::int64_t>{5, 3, 2}));
  // 7 x (0.5, 0.3, 0.2) = 3.5, 2.1, 1.4: floors 3, 2, 1, the last one to the largest remainder.
  EXPECT_EQ(allocate_quota(sizes, 7), (std::vector<std::int64_t>{4, 2, 1}));
  // Equal remainders go to the lower group index.
  EXPECT_EQ(allocate_quota(std::vector<std::int64_t>{1, 1, 1}, 2),
            (std::vector<std::int64_t>{1, 1, 0}));
  EXPECT_EQ(allocate_quota(sizes, 500), sizes);
  EXPECT_EQ(allocate_quota(sizes, 0), (std::vector<std::int64_t>{0, 0, 0}));
}

TEST(StandardiseRowsTest, ScalesEveryRowToZeroMeanAndUnitSdAndDropsConstantRows) {
  Eigen::MatrixXf features(3, 4);
  // clang-format off
  features << 1, 2, 3, 4,
              7, 7, 7, 7,
              100, 300, 100, 300;
  // clang-format on
  const Eigen::MatrixXd sut = standardise_rows(features);
  ASSERT_EQ(sut.rows(), 2);
  const double sd = std::sqrt(1.25);  // population sd of 1, 2, 3, 4
  EXPECT_NEAR(sut(0, 0), -1.5 / sd, 1e-12);
  EXPECT_NEAR(sut(0, 3), 1.5 / sd, 1e-12);
  EXPECT_NEAR(sut(1, 0), -1.0, 1e-12);
  EXPECT_NEAR(sut(1, 1), 1.0, 1e-12);
}

TEST(SelectSamplesTest, StandardisedRankingIsNotDominatedByTheLargestUnits) {
  // Row 0 varies in small units, row 1 in large ones.
  Eigen::MatrixXf features(2, 4);
  // clang-format off
  features << 0.0f, 0.01f, 0.01f, 0.01f,
              5.0f, 4.0f,  6.0f,  5.0f;
  // clang-format on
  scene::Sample sample;
  const std::vector<const scene::Sample*> samples(4, &sample);
  const SelectionInput input{.features = &features, .samples = samples, .quota = 2};
  // Raw, mean (0.0075, 5): squared distances 5.6e-5, 1, 1, 6.3e-6: row 0 hardly counts.
  EXPECT_EQ(select_samples(SelectionRule::kMeanFeature, input), (std::vector<std::int32_t>{3, 0}));
  // Standardised: row 0 = (-1.73, 0.58, 0.58, 0.58), row 1 = (0, -1.41, 1.41, 0): squared
  // distances 3, 2.33, 2.33, 0.33.
  EXPECT_EQ(select_samples(SelectionRule::kStandardisedMeanFeature, input),
            (std::vector<std::int32_t>{3, 1}));
}

TEST(SelectSamplesTest, ClassMeanSharesTheQuotaByMoveClass) {
  scene::Sample still{600.0, {1, 2, 0}, {1, 2, 0}};
  scene::Sample moves_to_0{600.0, {1, 2, 1}, {1, 0, 1}};  // node 1 moves to 0
  scene::Sample moves_to_1{600.0, {1, 2, 1}, {1, 1, 1}};  // node 1 moves to 1
  std::vector<const scene::Sample*> samples;
  for (int i = 0; i < 6; ++i) samples.push_back(&still);
  for (int i = 0; i < 3; ++i) samples.push_back(&moves_to_0);
  for (int i = 0; i < 3; ++i) samples.push_back(&moves_to_1);
  Eigen::MatrixXf features = Eigen::MatrixXf::Random(5, 12);
  const SelectionInput input{.features = &features, .samples = samples, .quota = 4};
  const std::vector<std::int32_t> sut = select_samples(SelectionRule::kClassMean, input);
  ASSERT_EQ(sut.size(), 4u);
  std::map<const scene::Sample*, int> per_class;
  for (const std::int32_t c : sut) ++per_class[samples[static_cast<std::size_t>(c)]];
  EXPECT_EQ(per_class[&still], 2);  // 4 x 6 / 12
  EXPECT_EQ(per_class[&moves_to_0], 1);
  EXPECT_EQ(per_class[&moves_to_1], 1);
}

TEST(SelectSamplesTest, RandomIsASeededSubsetWithoutRepeats) {
  scene::Sample sample;
  const std::vector<const scene::Sample*> samples(100, &sample);
  const Eigen::MatrixXf features = Eigen::MatrixXf::Zero(3, 100);
  SelectionInput input{.features = &features, .samples = samples, .quota = 20, .seed = 3};
  const auto a = select_samples(SelectionRule::kRandom, input);
  const auto b = select_samples(SelectionRule::kRandom, input);
  input.seed = 4;
  const auto c = select_samples(SelectionRule::kRandom, input);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  EXPECT_EQ(std::set<std::int32_t>(a.begin(), a.end()).size(), 20u);
}

class BufferCoverageTest : public ::testing::Test {
 protected:
  BufferCoverageTest() : model_(testing::tiny_mask(), 3), sessions_(testing::tiny_sessions()) {}

  // The hours of the day of M_0 built from D_0 with the rule, and of D_0.
  std::pair<std::map<std::int32_t, std::int64_t>, std::map<std::int32_t, std::int64_t>> hours(
      SelectionRule rule, std::int64_t* quota) {
    InMemoryStore store;
    BufferConfig config{.beta = 4.0, .selection = rule};
    BufferCurator curator(store, config);
    EXPECT_TRUE(curator.rebuild(model_, 0, sessions_[0]).ok());
    std::map<std::int32_t, std::int64_t> kept, source;
    const auto memory = load_all(store);  // kept alive: the loop reads into it
    for (const MemorySample& m : *memory) ++kept[hour_of(m.sample)];
    for (const SessionSample& s : sessions_[0]) ++source[hour_of(*s.sample)];
    *quota = buffer_quota(config, static_cast<std::int64_t>(sessions_[0].size()), 1);
    return {kept, source};
  }

  model::Gtm<float> model_;
  std::vector<std::vector<SessionSample>> sessions_;
};

TEST_F(BufferCoverageTest, StratifiedBufferCoversEveryHourOfTheTrainingDays) {
  std::int64_t quota = 0;
  const auto [kept, source] = hours(SelectionRule::kStratified, &quota);
  const auto n = static_cast<double>(sessions_[0].size());
  std::int64_t n_kept = 0;
  for (const auto& [hour, count] : kept) n_kept += count;
  EXPECT_EQ(n_kept, quota);
  ASSERT_GE(source.size(), 12u);  // the synthetic days span most of the day
  for (const auto& [hour, n_hour] : source) {
    const double share = static_cast<double>(quota) * static_cast<double>(n_hour) / n;
    const std::int64_t got = kept.count(hour) ? kept.at(hour) : 0;
    // Two strata per hour (moves or none), each within one of its proportional share.
    EXPECT_LE(std::abs(static_cast<double>(got) - share), 2.0) << "hour " << hour;
    if (share >= 2.0) {
      EXPECT_GT(got, 0) << "hour " << hour;
    }
  }
}

TEST_F(BufferCoverageTest, TheCuratorAppliesTheConfiguredRule) {
  std::int64_t quota = 0;
  InMemoryStore store;
  BufferCurator curator(store, BufferConfig{.beta = 4.0, .selection = SelectionRule::kRandom});
  ASSERT_TRUE(curator.rebuild(model_, 0, sessions_[0]).ok());
  const auto features = sample_features(model_, std::span<const SessionSample>(sessions_[0]));
  const std::vector<const scene::Sample*> samples = pointers(sessions_[0]);
  quota = buffer_quota(curator.config(), static_cast<std::int64_t>(samples.size()), 1);
  const SelectionInput input{
      .features = &features, .samples = samples, .quota = quota, .seed = selection_seed(1, 0, 0)};
  const std::vector<std::int32_t> expected = select_samples(SelectionRule::kRandom, input);
  std::set<SampleKey> expected_keys;
  for (const std::int32_t c : expected) {
    expected_keys.insert(sessions_[0][static_cast<std::size_t>(c)].key);
  }
  std::set<SampleKey> kept_keys;
  const auto memory = load_all(store);  // kept alive: the loop reads into it
  ASSERT_TRUE(memory.ok());
  for (const MemorySample& m : *memory) kept_keys.insert(m.key);
  EXPECT_EQ(kept_keys, expected_keys);
}

}  // namespace
}  // namespace streak::learn
