// SPDX-License-Identifier: Apache-2.0
// Buffer quotas: the paper's formula n_j = floor(|D_j| / (beta (k - j + 1))), the geometric rule
// and its exact reproduction of the paper's Table V, the weights, and the two growth laws
// (harmonic vs bounded).
#include "streak/learn/buffer_quota.hpp"

#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

namespace streak::learn {
namespace {

class BufferQuotaTest : public ::testing::Test {
 protected:
  BufferConfig paper_{};
  BufferConfig geometric_{.rule = BufferRule::kGeometric};
  const std::vector<std::int64_t> table5_sizes_ = std::vector<std::int64_t>(5, 5175);
};

TEST_F(BufferQuotaTest, PaperFormulaKeepsFloorOfSizeOverBetaTimesAge) {
  EXPECT_EQ(buffer_quota(paper_, 5175, 1), 517);
  EXPECT_EQ(buffer_quota(paper_, 5175, 2), 258);
  EXPECT_EQ(buffer_quota(paper_, 5175, 3), 172);
  EXPECT_EQ(buffer_quota(paper_, 5175, 4), 129);
  EXPECT_EQ(buffer_quota(paper_, 5175, 5), 103);
  EXPECT_EQ(buffer_quota(paper_, 5503, 1), 550);
  EXPECT_EQ(buffer_quota(paper_, 9, 1), 0);
}

TEST_F(BufferQuotaTest, GeometricRuleKeepsCeilThenTwoThirdsOfThePreviousQuota) {
  EXPECT_EQ(buffer_quota(geometric_, 5175, 1), 518);
  EXPECT_EQ(buffer_quota(geometric_, 5175, 2), 345);
  EXPECT_EQ(buffer_quota(geometric_, 5175, 3), 230);
  EXPECT_EQ(buffer_quota(geometric_, 5175, 4), 153);
}

TEST_F(BufferQuotaTest, GeometricRuleReproducesThePapersTableVExactly) {
  EXPECT_EQ(buffer_sizes(geometric_, table5_sizes_),
            (std::vector<std::int64_t>{518, 863, 1093, 1246, 1348}));
  EXPECT_EQ(streak_training_sizes(geometric_, table5_sizes_),
            (std::vector<std::int64_t>{5175, 5693, 6038, 6268, 6421}));
}

TEST_F(BufferQuotaTest, PaperFormulaMissesTableVFromLs2On) {
  const auto sut = streak_training_sizes(paper_, table5_sizes_);
  EXPECT_EQ(sut, (std::vector<std::int64_t>{5175, 5692, 5950, 6122, 6251}));
  std::printf("Table V at |D| = 5175, beta 10: paper formula");
  for (auto n : sut) std::printf(" %lld", static_cast<long long>(n));
  std::printf("; geometric");
  for (auto n : streak_training_sizes(geometric_, table5_sizes_)) {
    std::printf(" %lld", static_cast<long long>(n));
  }
  std::printf("; paper 5175 5693 6038 6268 6421\n");
}

TEST_F(BufferQuotaTest, JointTrainsOnEverySessionSoFar) {
  EXPECT_EQ(joint_training_sizes(table5_sizes_),
            (std::vector<std::int64_t>{5175, 10350, 15525, 20700, 25875}));
}

TEST_F(BufferQuotaTest, WeightsFollowTheRule) {
  EXPECT_DOUBLE_EQ(buffer_weight(paper_, 1), 0.1);
  EXPECT_DOUBLE_EQ(buffer_weight(paper_, 3), 1.0 / 30.0);
  EXPECT_DOUBLE_EQ(buffer_weight(geometric_, 1), 0.1);
  EXPECT_DOUBLE_EQ(buffer_weight(geometric_, 3), 0.1 * (2.0 / 3.0) * (2.0 / 3.0));
}

TEST_F(BufferQuotaTest, FormulaGrowsWithoutBoundButGeometricStaysBelowThreeTenthsOfD) {
  const std::vector<std::int64_t> sizes(200, 5175);
  const auto formula = buffer_sizes(paper_, sizes);
  const auto geometric = buffer_sizes(geometric_, sizes);
  for (const auto n : geometric) EXPECT_LE(n, 3 * 518);
  EXPECT_GT(formula.back(), formula[19] + 500);  // harmonic: ~ (|D| / beta) ln k
  EXPECT_EQ(geometric.back(), geometric[40]);    // converged
}

TEST_F(BufferQuotaTest, NamesParseAndInvalidConfigsAreRejected) {
  EXPECT_EQ(*parse_buffer_rule("geometric"), BufferRule::kGeometric);
  EXPECT_EQ(*parse_buffer_rule("paper"), BufferRule::kPaper);
  EXPECT_FALSE(parse_buffer_rule("harmonic").ok());
  EXPECT_FALSE(validate_buffer_config({.beta = 0.5}).ok());
  EXPECT_FALSE(validate_buffer_config({.geometric_keep = 1.0}).ok());
  EXPECT_TRUE(validate_buffer_config({}).ok());
}

}  // namespace
}  // namespace streak::learn
