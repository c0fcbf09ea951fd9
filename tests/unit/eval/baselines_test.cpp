// SPDX-License-Identifier: Apache-2.0
// The baseline formulas on a four-node scene worked out by hand: a room (0), a table (1) and a
// shelf (2) that never move, and a mug (3), the only evaluated node (mask row 3 = [1 1 1 0]).
#include "streak/eval/baselines.hpp"

#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

namespace streak::eval {
namespace {

using scene::kNoParent;

constexpr scene::NodeIndex kRoom = 0;
constexpr scene::NodeIndex kTable = 1;
constexpr scene::NodeIndex kShelf = 2;
constexpr Eigen::Index kMug = 3;

scene::ParentVector state(scene::NodeIndex mug_parent) {
  return {kNoParent, kRoom, kRoom, mug_parent};
}

scene::Sample sample(double time_min, scene::NodeIndex mug_before, scene::NodeIndex mug_after) {
  return scene::Sample{time_min, state(mug_before), state(mug_after)};
}

Eigen::MatrixXf mask() {
  Eigen::MatrixXf m = Eigen::MatrixXf::Zero(4, 4);
  m.row(kMug) << 1.0f, 1.0f, 1.0f, 0.0f;
  return m;
}

scene::Day day(std::vector<scene::Sample> samples) {
  scene::Day d;
  d.samples = std::move(samples);
  return d;
}

class CooccurrenceTest : public ::testing::Test {
 protected:
  // Two samples, the mug on the table before both: all_edges = 1 + counts, column sums
  // [8, 6, 4, 4], n + 1 = 3.
  std::vector<scene::Day> train_{day({sample(10, kTable, kTable), sample(20, kTable, kShelf)})};
};

TEST_F(CooccurrenceTest, CountsBeforeStatesDividesByColumnSumsThenBySamplesPlusOne) {
  const Eigen::MatrixXf sut = fit_cooccurrence(train_, 4);
  EXPECT_FLOAT_EQ(sut(kMug, kRoom), 1.0f / 8 / 3);
  EXPECT_FLOAT_EQ(sut(kMug, kTable), 3.0f / 6 / 3);  // the two before-states, not the after
  EXPECT_FLOAT_EQ(sut(kMug, kShelf), 1.0f / 4 / 3);
  EXPECT_FLOAT_EQ(sut(kTable, kRoom), 3.0f / 8 / 3);
  EXPECT_FLOAT_EQ(sut(kRoom, kRoom), 1.0f / 8 / 3);
}

TEST_F(CooccurrenceTest, StaticSemanticIgnoresTheInputAndNormalisesTheMugRow) {
  StaticSemantic sut(mask(), fit_cooccurrence(train_, 4));
  const Eigen::MatrixXf out = sut.step(edges_from_parents(state(kShelf)), 30);
  // [1/24, 4/24, 2/24, diagonal <- input 0] / (7/24)
  EXPECT_NEAR(out(kMug, kRoom), 1.0 / 7, 1e-6);
  EXPECT_NEAR(out(kMug, kTable), 4.0 / 7, 1e-6);
  EXPECT_NEAR(out(kMug, kShelf), 2.0 / 7, 1e-6);
  EXPECT_EQ(out(kMug, kMug), 0.0f);
  EXPECT_EQ(out(kTable, kRoom), 1.0f);  // a static row copies the input
  EXPECT_EQ(row_argmax(out, kMug), kTable);
}

TEST_F(CooccurrenceTest, LastSeenAndStaticSemanticMixesTheInputWithTheUniformTerm) {
  LastSeenAndStaticSemantic sut(mask(), fit_cooccurrence(train_, 4));
  const Eigen::MatrixXf out = sut.step(edges_from_parents(state(kShelf)), 30);
  // C * (E 0.6 + 0.4 / 4) = [1/24 0.1, 1/6 0.1, 1/12 0.7] = [1, 4, 14] / 240
  EXPECT_NEAR(out(kMug, kRoom), 1.0 / 19, 1e-6);
  EXPECT_NEAR(out(kMug, kTable), 4.0 / 19, 1e-6);
  EXPECT_NEAR(out(kMug, kShelf), 14.0 / 19, 1e-6);
  EXPECT_EQ(row_argmax(out, kMug), kShelf);
}

class LastSeenTest : public ::testing::Test {
 protected:
  LastSeen sut{mask()};
};

TEST_F(LastSeenTest, ReturnsOneHotInputUnchanged) {
  const Eigen::MatrixXf in = edges_from_parents(state(kShelf));
  EXPECT_TRUE(sut.step(in, 10).isApprox(in, 0.0f));
  EXPECT_EQ(sut.name(), "LastSeen");
}

TEST_F(LastSeenTest, RenormalisesADistributionRow) {
  Eigen::MatrixXf in = edges_from_parents(state(kShelf));
  in.row(kMug) << 0.5f, 1.0f, 0.5f, 0.0f;
  const Eigen::MatrixXf out = sut.step(in, 10);
  EXPECT_FLOAT_EQ(out(kMug, kTable), 0.5f);
  EXPECT_FLOAT_EQ(out(kMug, kRoom), 0.25f);
}

class FremenTest : public ::testing::Test {
 protected:
  // The mug is on the table at midnight and on the shelf at noon: for T = infinity amplitude
  // 1/2 and phase 0 for both; for T = 1440 amplitude 1/2, phase 0 (table) and pi (shelf).
  static constexpr double kPeriods[] = {std::numeric_limits<double>::infinity(), 1440.0};
  std::vector<scene::Day> train_{day({sample(0, kTable, kTable), sample(720, kTable, kShelf)})};
  std::vector<SpectralComponent> components_ = fit_spectral_components(train_, 4, kPeriods);
};

TEST_F(FremenTest, FitsAmplitudeAndPhaseFromAfterStatesAndTimes) {
  ASSERT_EQ(components_.size(), 2U);
  const SpectralComponent& mean = components_[0];
  const SpectralComponent& daily = components_[1];
  EXPECT_FLOAT_EQ(mean.amplitude(kMug, kTable), 0.5f);
  EXPECT_FLOAT_EQ(mean.amplitude(kMug, kShelf), 0.5f);
  EXPECT_EQ(mean.phase(kMug, kShelf), 0.0f);
  EXPECT_FLOAT_EQ(daily.amplitude(kMug, kTable), 0.5f);
  EXPECT_FLOAT_EQ(daily.amplitude(kMug, kShelf), 0.5f);
  EXPECT_EQ(daily.phase(kMug, kTable), 0.0f);
  EXPECT_NEAR(daily.phase(kMug, kShelf), std::numbers::pi, 1e-6);
  EXPECT_EQ(daily.amplitude(kMug, kRoom), 0.0f);
}

TEST_F(FremenTest, PriorFollowsTheTimeOfDay) {
  Fremen sut(mask(), components_);
  const Eigen::MatrixXf in = edges_from_parents(state(kShelf));
  // t = 0: table 2 A_inf + 2 A_1440 cos(0) = 2, shelf 1 + cos(-pi) = 0.
  const Eigen::MatrixXf midnight = sut.step(in, 0);
  EXPECT_NEAR(midnight(kMug, kTable), 1.0, 1e-6);
  EXPECT_NEAR(midnight(kMug, kShelf), 0.0, 1e-6);
  // t = 720: table 1 + cos(pi) = 0, shelf 1 + cos(0) = 2.
  const Eigen::MatrixXf noon = sut.step(in, 720);
  EXPECT_NEAR(noon(kMug, kTable), 0.0, 1e-6);
  EXPECT_NEAR(noon(kMug, kShelf), 1.0, 1e-6);
  EXPECT_EQ(row_argmax(noon, kMug), kShelf);
}

TEST_F(FremenTest, StateConditionedDecaysFromTheInputTowardsThePrior) {
  FremenStateConditioned sut(mask(), components_);
  // t = 0, mug on the shelf: table 2 + (0 - 2) d, shelf 0 + (1 - 0) d, d = exp(-10 / 25);
  // row sum 2 - d.
  const double d = std::exp(-0.4);
  const Eigen::MatrixXf out = sut.step(edges_from_parents(state(kShelf)), 0);
  EXPECT_NEAR(out(kMug, kTable), 2 * (1 - d) / (2 - d), 1e-6);
  EXPECT_NEAR(out(kMug, kShelf), d / (2 - d), 1e-6);
  EXPECT_NEAR(out(kMug, kRoom), 0.0, 1e-6);
  EXPECT_EQ(row_argmax(out, kMug), kShelf);
}

class MakeBaselinesTest : public ::testing::Test {};

TEST_F(MakeBaselinesTest, BuildsTheFiveBaselinesInThePublishedOrder) {
  const std::vector<scene::Day> train{day({sample(0, kTable, kTable)})};
  const auto sut = make_baselines(train, mask());
  ASSERT_EQ(sut.size(), 5U);
  EXPECT_EQ(sut[0]->name(), "LastSeen");
  EXPECT_EQ(sut[1]->name(), "StaticSemantic");
  EXPECT_EQ(sut[2]->name(), "LastSeenAndStaticSemantic");
  EXPECT_EQ(sut[3]->name(), "Fremen");
  EXPECT_EQ(sut[4]->name(), "FremenStateConditioned");
}

}  // namespace
}  // namespace streak::eval
