// SPDX-License-Identifier: Apache-2.0
// AdamRule against hand-computed first steps (PyTorch semantics, bias correction included) and
// against the known minimum of a separable quadratic, in float and double.
#include "streak/model/adam.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace streak::model {
namespace {

class AdamRuleTest : public ::testing::Test {};

TEST_F(AdamRuleTest, FirstStepMovesEveryParameterByAboutTheLearningRate) {
  // After one step m_hat = g and v_hat = g^2, so the step is lr g / (|g| + eps).
  const AdamRule sut;
  Eigen::VectorXd params(3);
  params << 1.0, -2.0, 0.5;
  const Eigen::VectorXd start = params;
  Eigen::VectorXd grad(3);
  grad << 0.3, -4.0, 1e-3;
  auto state = AdamState<double>::zeros(3);
  sut.update<double>(params, grad, state);
  for (Eigen::Index k = 0; k < 3; ++k) {
    EXPECT_NEAR(params[k], start[k] - 1e-3 * grad[k] / (std::abs(grad[k]) + 1e-8), 1e-15);
  }
  EXPECT_EQ(state.step, 1);
}

TEST_F(AdamRuleTest, SecondStepMatchesTheFormulaByHand) {
  const AdamRule sut(AdamConfig{.learning_rate = 0.1, .beta1 = 0.8, .beta2 = 0.9, .epsilon = 1e-3});
  Eigen::VectorXd params = Eigen::VectorXd::Constant(1, 2.0);
  auto state = AdamState<double>::zeros(1);
  const double g1 = 0.5, g2 = -1.5;
  sut.update<double>(params, Eigen::VectorXd::Constant(1, g1), state);
  sut.update<double>(params, Eigen::VectorXd::Constant(1, g2), state);

  double theta = 2.0, m = 0.0, v = 0.0;
  const double grads[] = {g1, g2};
  for (int t = 1; t <= 2; ++t) {
    const double g = grads[t - 1];
    m = 0.8 * m + 0.2 * g;
    v = 0.9 * v + 0.1 * g * g;
    const double m_hat = m / (1.0 - std::pow(0.8, t));
    const double v_hat = v / (1.0 - std::pow(0.9, t));
    theta -= 0.1 * m_hat / (std::sqrt(v_hat) + 1e-3);  // PyTorch: eps after the bias correction
  }
  EXPECT_NEAR(params[0], theta, 1e-14);
  EXPECT_NEAR(state.m[0], m, 1e-15);
  EXPECT_NEAR(state.v[0], v, 1e-15);
  EXPECT_EQ(state.step, 2);
}

template <class Scalar>
class AdamRuleQuadraticTest : public ::testing::Test {};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(AdamRuleQuadraticTest, Scalars);

TYPED_TEST(AdamRuleQuadraticTest, ReachesTheMinimumOfAQuadratic) {
  // f(x) = sum_k a_k (x_k - c_k)^2, minimum at x = c; gradient 2 a (x - c).
  using Vector = Eigen::Matrix<TypeParam, Eigen::Dynamic, 1>;
  const AdamRule sut(AdamConfig{.learning_rate = 1e-2});
  Vector a(4), c(4), x = Vector::Zero(4);
  a << TypeParam(1), TypeParam(10), TypeParam(0.1), TypeParam(3);
  c << TypeParam(1), TypeParam(-2), TypeParam(0.5), TypeParam(3);
  auto state = AdamState<TypeParam>::zeros(4);
  for (int step = 0; step < 6000; ++step) {
    const Vector grad = TypeParam(2) * a.cwiseProduct(x - c);
    sut.update<TypeParam>(x, grad, state);
  }
  const double tolerance = std::is_same_v<TypeParam, float> ? 5e-3 : 1e-3;
  EXPECT_LE(static_cast<double>((x - c).cwiseAbs().maxCoeff()), tolerance);
}

}  // namespace
}  // namespace streak::model
