// SPDX-License-Identifier: Apache-2.0
// The flat parameter layout (block sizes, contiguous offsets, names) and the PyTorch-style,
// library-independent initialisation; the time context's documented order.
#include "streak/model/param_layout.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "streak/model/time_context.hpp"

namespace streak::model {
namespace {

class ParamLayoutTest : public ::testing::Test {};

TEST_F(ParamLayoutTest, HomerVocabularyHasAbout9400Parameters) {
  const ParamLayout sut(108);
  // h(2N+1) + h + h^2 + h + 2 (h 114 + h + h + 1)
  EXPECT_EQ(sut.n_params(), 20 * 217 + 20 + 400 + 20 + 2 * (20 * 114 + 20 + 20 + 1));
  EXPECT_EQ(sut.n_params(), 9422);
}

TEST_F(ParamLayoutTest, BlocksAreContiguousInSpecOrder) {
  const ParamLayout sut(6);
  const char* names[] = {"W1", "b1", "W2", "b2", "V1", "v1", "V2", "v2", "U1", "u1", "U2", "u2"};
  Eigen::Index offset = 0;
  for (std::size_t k = 0; k < kBlockCount; ++k) {
    EXPECT_EQ(sut.blocks()[k].name, names[k]);
    EXPECT_EQ(sut.blocks()[k].offset, offset);
    offset += sut.blocks()[k].size();
  }
  EXPECT_EQ(offset, sut.n_params());
  EXPECT_EQ(sut.block(Block::kW1).cols, 13);
  EXPECT_EQ(sut.block(Block::kV1).cols, kMessage);
  EXPECT_EQ(sut.find("U2"), Block::kU2);
  EXPECT_FALSE(sut.find("W3").has_value());
}

TEST_F(ParamLayoutTest, ViewsAliasTheFlatVector) {
  const ParamLayout layout(4);
  Eigen::VectorXd flat = Eigen::VectorXd::Zero(layout.n_params());
  ParamViews<double> sut(layout, flat.data());
  sut.v1(2, kMsgPair + 1) = 5.0;  // column-major inside the block
  EXPECT_EQ(flat[layout.block(Block::kV1).offset + (kMsgPair + 1) * kHidden + 2], 5.0);
  sut.u2_bias[0] = 7.0;
  EXPECT_EQ(flat[layout.n_params() - 1], 7.0);
}

TEST_F(ParamLayoutTest, InitIsUniformWithinOneOverSqrtFanIn) {
  const ParamLayout layout(108);
  const Eigen::VectorXd sut = init_params(layout, 42);
  for (const BlockInfo& block : layout.blocks()) {
    const double bound = 1.0 / std::sqrt(static_cast<double>(block.fan_in));
    const auto values = sut.segment(block.offset, block.size());
    EXPECT_LE(values.cwiseAbs().maxCoeff(), bound) << block.name;
    if (block.size() >= 400) {  // a uniform on [-b, b] has mean 0 and spread close to b
      EXPECT_NEAR(values.mean(), 0.0, 0.15 * bound) << block.name;
      EXPECT_GT(values.cwiseAbs().maxCoeff(), 0.9 * bound) << block.name;
    }
  }
}

TEST_F(ParamLayoutTest, InitIsIdenticalAcrossStandardLibraries) {
  // std::mt19937_64 is fully specified: its first output for the default seed 5489 is
  // 14514284786278117030 in every library. The hand-rolled uniform keeps the top 53 bits.
  const ParamLayout layout(3);
  const Eigen::VectorXd sut = init_params(layout, 5489);
  const double u = static_cast<double>(14514284786278117030ULL >> 11) * 0x1.0p-53;
  EXPECT_EQ(sut[0], (2.0 * u - 1.0) / std::sqrt(7.0));
  EXPECT_EQ(init_params(layout, 5489), sut);
  EXPECT_NE(init_params(layout, 5490), sut);
}

class TimeContextTest : public ::testing::Test {};

TEST_F(TimeContextTest, HoldsSinThenCosForEachPeriodInIncreasingOrder) {
  const auto sut = time_context(2.5);  // a quarter of the 10-minute period
  EXPECT_NEAR(sut[0], 1.0, 1e-15);
  EXPECT_NEAR(sut[1], 0.0, 1e-15);
  for (std::size_t k = 0; k < kContextPeriodsMin.size(); ++k) {
    const double angle = 2.0 * std::numbers::pi * 2.5 / kContextPeriodsMin[k];
    EXPECT_EQ(sut[static_cast<Eigen::Index>(2 * k)], std::sin(angle));
    EXPECT_EQ(sut[static_cast<Eigen::Index>(2 * k + 1)], std::cos(angle));
  }
  EXPECT_EQ(kContextPeriodsMin.back(), 1440.0);
}

TEST_F(TimeContextTest, IsPeriodicOverADay) {
  EXPECT_LE((time_context(1500.0) - time_context(60.0)).cwiseAbs().maxCoeff(), 1e-12);
}

}  // namespace
}  // namespace streak::model
