// SPDX-License-Identifier: Apache-2.0
// Tests of the torch-order float32 helpers: the row sum's grouping is visible when one large
// value swallows the ones added to it one at a time but not the ones pre-summed in other lanes.
#include "streak/eval/detail/torch_float.hpp"

#include <vector>

#include <gtest/gtest.h>

namespace streak::eval::detail {
namespace {

class TorchRowSumTest : public ::testing::Test {
 protected:
  // 2^24 first, then ones: 2^24 + 1 rounds back to 2^24 in float32.
  static std::vector<float> big_then_ones(std::size_t n) {
    std::vector<float> x(n, 1.0f);
    x[0] = 16777216.0f;
    return x;
  }
};

TEST_F(TorchRowSumTest, SumsSmallIntegersExactly) {
  const std::vector<float> x(108, 1.0f);
  EXPECT_EQ(torch_row_sum(x.data(), 108, kTorchLanesAvx512), 108.0f);
  EXPECT_EQ(torch_row_sum(x.data(), 108, kTorchLanesAvx2), 108.0f);
  EXPECT_EQ(torch_row_sum(x.data(), 3, kTorchLanesAvx512), 3.0f);
  EXPECT_EQ(torch_row_sum(x.data(), 0, kTorchLanesAvx512), 0.0f);
}

TEST_F(TorchRowSumTest, GroupsLikeTorchsVectorisedCascadeWithAvx512Lanes) {
  // Lane 0 adds its five ones to 2^24 one by one (all lost); the other 15 lanes (6 ones each)
  // and the 12-element tail are summed apart and then added to the big value: 2^24 + 102.
  const std::vector<float> x = big_then_ones(108);
  EXPECT_EQ(torch_row_sum(x.data(), 108, kTorchLanesAvx512), 16777216.0f + 102.0f);
  // A plain left-to-right float sum would lose every one.
  float naive = 0.0f;
  for (float v : x) naive += v;
  EXPECT_EQ(naive, 16777216.0f);
}

TEST_F(TorchRowSumTest, AddsTheScalarTailBeforeTheLanes) {
  // n = 17 with 16 lanes: one vector of ones and a one-element tail holding 2^24. The tail
  // starts the final sum, so the 16 lanes are added to 2^24 one at a time and all lost; a
  // left-to-right sum keeps them (16 + 2^24 is exact).
  std::vector<float> x(17, 1.0f);
  x[16] = 16777216.0f;
  EXPECT_EQ(torch_row_sum(x.data(), 17, kTorchLanesAvx512), 16777216.0f);
  float naive = 0.0f;
  for (float v : x) naive += v;
  EXPECT_EQ(naive, 16777216.0f + 16.0f);
}

class ReplaceMaskedAndNormalizeTest : public ::testing::Test {};

TEST_F(ReplaceMaskedAndNormalizeTest, CopiesMaskedEntriesFromEdgesThenNormalisesRows) {
  Eigen::MatrixXf sut(2, 2);
  sut << 3.0f, 1.0f, 5.0f, 7.0f;
  Eigen::MatrixXf edges(2, 2);
  edges << 0.0f, 2.0f, 1.0f, 0.0f;
  Eigen::MatrixXf mask(2, 2);
  mask << 1.0f, 0.0f, 0.0f, 0.0f;
  replace_masked_and_normalize(sut, edges, mask, kTorchLanesAvx512);
  // Row 0: [3, edges 2] / (5 + 1e-8); row 1 (fully masked) copies the edges [1, 0].
  EXPECT_FLOAT_EQ(sut(0, 0), 0.6f);
  EXPECT_FLOAT_EQ(sut(0, 1), 0.4f);
  EXPECT_FLOAT_EQ(sut(1, 0), 1.0f);
  EXPECT_EQ(sut(1, 1), 0.0f);
}

TEST_F(ReplaceMaskedAndNormalizeTest, LeavesAZeroRowZero) {
  Eigen::MatrixXf sut = Eigen::MatrixXf::Zero(2, 2);
  const Eigen::MatrixXf mask = Eigen::MatrixXf::Ones(2, 2);
  replace_masked_and_normalize(sut, Eigen::MatrixXf::Zero(2, 2), mask, kTorchLanesAvx512);
  EXPECT_TRUE(sut.isZero(0.0f));  // 0 / (0 + 1e-8)
}

}  // namespace
}  // namespace streak::eval::detail
