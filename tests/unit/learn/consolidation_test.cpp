// SPDX-License-Identifier: Apache-2.0
// Consolidation (EWC): the penalty's value against its formula, its gradient against central
// finite differences, the replace and online Fisher modes; the Fisher against the mean of
// squared per-sample gradients computed directly with the model.
#include "streak/learn/consolidation.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "learn_fixture.hpp"
#include "streak/model/edges.hpp"
#include "streak/model/gtm.hpp"

namespace streak::learn {
namespace {

Eigen::VectorXf random_vector(Eigen::Index n, std::mt19937_64& rng, float lo, float hi) {
  std::uniform_real_distribution<float> uniform(lo, hi);
  Eigen::VectorXf v(n);
  for (Eigen::Index i = 0; i < n; ++i) v[i] = uniform(rng);
  return v;
}

class ConsolidationTest : public ::testing::Test {
 protected:
  static constexpr Eigen::Index kParams = 64;
  ConsolidationTest() : rng_(5) {
    fisher_ = random_vector(kParams, rng_, 0.0f, 2.0f);
    anchor_ = random_vector(kParams, rng_, -1.0f, 1.0f);
    params_ = random_vector(kParams, rng_, -1.0f, 1.0f);
  }
  std::mt19937_64 rng_;
  Eigen::VectorXf fisher_, anchor_, params_;
};

TEST_F(ConsolidationTest, InactiveBeforeConsolidateAddsNothing) {
  Consolidation sut;
  EXPECT_FALSE(sut.active());
  EXPECT_EQ(sut.penalty(params_), 0.0);
  Eigen::VectorXf grad = Eigen::VectorXf::Ones(kParams);
  sut.add_gradient(params_, grad);
  EXPECT_TRUE(grad.isOnes());
}

TEST_F(ConsolidationTest, PenaltyIsHalfLambdaTimesFisherWeightedSquaredDistance) {
  Consolidation sut(ConsolidationConfig{.lambda = 200.0});
  sut.consolidate(fisher_, anchor_);
  double expected = 0.0;
  for (Eigen::Index i = 0; i < kParams; ++i) {
    const double d = static_cast<double>(params_[i]) - static_cast<double>(anchor_[i]);
    expected += static_cast<double>(fisher_[i]) * d * d;
  }
  expected *= 200.0 / 2.0;
  EXPECT_NEAR(sut.penalty(params_), expected, 1e-9 * expected);
  EXPECT_EQ(sut.penalty(anchor_), 0.0);
}

TEST_F(ConsolidationTest, GradientMatchesCentralFiniteDifferences) {
  Consolidation sut(ConsolidationConfig{.lambda = 200.0});
  sut.consolidate(fisher_, anchor_);
  Eigen::VectorXf grad = Eigen::VectorXf::Zero(kParams);
  sut.add_gradient(params_, grad);
  for (Eigen::Index i = 0; i < kParams; ++i) {
    // The step as float rounds it, so divide by the step actually taken.
    Eigen::VectorXf plus = params_;
    Eigen::VectorXf minus = params_;
    plus[i] += 1e-2f;
    minus[i] -= 1e-2f;
    const double step = static_cast<double>(plus[i]) - static_cast<double>(minus[i]);
    const double numeric = (sut.penalty(plus) - sut.penalty(minus)) / step;
    EXPECT_NEAR(grad[i], numeric, 1e-4 * std::max(1.0, std::abs(numeric))) << "parameter " << i;
  }
}

TEST_F(ConsolidationTest, AddGradientAccumulatesIntoTheModelGradient) {
  Consolidation sut(ConsolidationConfig{.lambda = 3.0});
  sut.consolidate(fisher_, anchor_);
  Eigen::VectorXf grad = Eigen::VectorXf::Constant(kParams, 0.5f);
  sut.add_gradient(params_, grad);
  for (Eigen::Index i = 0; i < kParams; ++i) {
    EXPECT_FLOAT_EQ(grad[i], 0.5f + 3.0f * fisher_[i] * (params_[i] - anchor_[i]));
  }
}

TEST_F(ConsolidationTest, ReplaceModeKeepsOnlyTheNewFisherAndAnchor) {
  Consolidation sut(ConsolidationConfig{.fisher_mode = FisherMode::kReplace});
  sut.consolidate(fisher_, anchor_);
  const Eigen::VectorXf fisher2 = random_vector(kParams, rng_, 0.0f, 1.0f);
  sut.consolidate(fisher2, params_);
  EXPECT_TRUE(testing::bitwise_equal(sut.fisher(), fisher2));
  EXPECT_TRUE(testing::bitwise_equal(sut.anchor(), params_));
}

TEST_F(ConsolidationTest, OnlineModeDecaysTheOldFisher) {
  Consolidation sut(ConsolidationConfig{.fisher_mode = FisherMode::kOnline, .gamma = 0.9});
  sut.consolidate(fisher_, anchor_);
  EXPECT_TRUE(testing::bitwise_equal(sut.fisher(), fisher_));  // first session: F = F_new
  const Eigen::VectorXf fisher2 = random_vector(kParams, rng_, 0.0f, 1.0f);
  sut.consolidate(fisher2, params_);
  for (Eigen::Index i = 0; i < kParams; ++i) {
    EXPECT_FLOAT_EQ(sut.fisher()[i], 0.9f * fisher_[i] + fisher2[i]);
  }
}

TEST_F(ConsolidationTest, InvalidConfigIsRejected) {
  EXPECT_FALSE(validate_consolidation_config({.lambda = -1.0}).ok());
  EXPECT_FALSE(validate_consolidation_config({.gamma = 1.5}).ok());
  EXPECT_TRUE(validate_consolidation_config({}).ok());
  EXPECT_EQ(*parse_fisher_mode("online"), FisherMode::kOnline);
  EXPECT_FALSE(parse_fisher_mode("sometimes").ok());
}

class FisherTest : public ::testing::Test {
 protected:
  FisherTest() : model_(testing::tiny_mask(), 11), sessions_(testing::tiny_sessions()) {}
  model::Gtm<float> model_;
  std::vector<std::vector<SessionSample>> sessions_;
};

TEST_F(FisherTest, EqualsTheMeanOfSquaredPerSampleGradients) {
  const std::span<const SessionSample> samples(sessions_[0].data(), 40);
  const Eigen::VectorXf params_before = model_.params();
  const Eigen::VectorXf sut = compute_fisher(model_, samples);

  Eigen::VectorXd expected = Eigen::VectorXd::Zero(model_.n_params());
  Eigen::VectorXf grad(model_.n_params());
  for (const SessionSample& item : samples) {
    const Eigen::MatrixXf edges = model::one_hot_edges<float>(item.sample->before);
    model_.loss_and_gradient(edges, item.sample->after, item.sample->time_min, grad);
    for (Eigen::Index i = 0; i < grad.size(); ++i) {
      expected[i] += static_cast<double>(grad[i]) * static_cast<double>(grad[i]);
    }
  }
  expected /= static_cast<double>(samples.size());
  ASSERT_EQ(sut.size(), model_.n_params());
  for (Eigen::Index i = 0; i < sut.size(); ++i) {
    EXPECT_NEAR(sut[i], expected[i], 1e-6 * std::max(1e-12, expected[i])) << "parameter " << i;
  }
  EXPECT_GT(sut.maxCoeff(), 0.0f);
  EXPECT_GE(sut.minCoeff(), 0.0f);
  EXPECT_TRUE(testing::bitwise_equal(model_.params(), params_before));
}

}  // namespace
}  // namespace streak::learn
