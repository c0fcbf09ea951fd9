// SPDX-License-Identifier: Apache-2.0
// The fast GTM forward pass against the literal formulas (gtm_reference.hpp), in double and
// float, on one-hot and soft edges, plus the output contract: masked softmax rows sum to 1,
// other rows copy the input, L_model is the mean cross-entropy, inference is the row argmax.
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "gtm_reference.hpp"
#include "streak/model/edges.hpp"
#include "streak/model/gtm.hpp"
#include "synthetic_scene.hpp"

namespace streak::model {
namespace {

using testing::make_synthetic_scene;
using testing::random_soft_edges;
using testing::reference_forward;
using testing::reference_loss;

template <class Scalar>
double max_abs_difference(const Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>& a,
                          const Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>& b) {
  return static_cast<double>((a - b).cwiseAbs().maxCoeff());
}

class GtmTest : public ::testing::Test {
 protected:
  // Fast and reference outputs agree within tolerance (absolute, values are O(1)).
  template <class Scalar>
  void expect_matches_reference(std::int32_t n_nodes, bool soft, double tolerance) {
    const auto scene = make_synthetic_scene(n_nodes, 11);
    Gtm<Scalar> sut(DynamicMask::from_movable(scene.movable), 7);
    std::mt19937_64 rng(3);
    for (int trial = 0; trial < 2; ++trial) {
      const Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic> edges =
          soft ? random_soft_edges<Scalar>(scene, rng)
               : one_hot_edges<Scalar>(scene.random_state(rng));
      const double time = 17.0 + 333.3 * trial;
      const auto& fast = sut.forward(edges, time);
      const auto ref =
          reference_forward<Scalar>(sut.layout(), sut.params(), sut.mask(), edges, time);
      EXPECT_LE(max_abs_difference<Scalar>(fast.importance, ref.importance), tolerance);
      EXPECT_LE(max_abs_difference<Scalar>(fast.logits, ref.logits), tolerance);
      EXPECT_LE(max_abs_difference<Scalar>(fast.probabilities, ref.probabilities), tolerance);
      EXPECT_LE(max_abs_difference<Scalar>(fast.features, ref.features), tolerance);
    }
  }
};

TEST_F(GtmTest, FastForwardMatchesReferenceOnOneHotEdgesInDouble) {
  expect_matches_reference<double>(7, false, 1e-12);
  expect_matches_reference<double>(23, false, 1e-12);
}

TEST_F(GtmTest, FastForwardMatchesReferenceOnSoftEdgesInDouble) {
  expect_matches_reference<double>(7, true, 1e-12);
  expect_matches_reference<double>(23, true, 1e-12);
}

TEST_F(GtmTest, FastForwardMatchesReferenceInFloat) {
  expect_matches_reference<float>(7, false, 2e-5);
  expect_matches_reference<float>(23, true, 2e-5);
}

TEST_F(GtmTest, FastForwardMatchesReferenceAtHomerSize) {
  expect_matches_reference<double>(108, true, 1e-11);
}

TEST_F(GtmTest, EvaluatedRowsAreMaskedDistributionsAndOtherRowsCopyTheInput) {
  const auto scene = make_synthetic_scene(40, 5);
  Gtm<float> sut(DynamicMask::from_movable(scene.movable), 1);
  std::mt19937_64 rng(9);
  const Eigen::MatrixXf edges = random_soft_edges<float>(scene, rng);
  const auto& output = sut.forward(edges, 600.0);
  for (std::int32_t i = 0; i < 40; ++i) {
    if (!sut.mask().evaluated(i)) {
      EXPECT_EQ(output.probabilities.row(i), edges.row(i)) << "row " << i;
      continue;
    }
    EXPECT_NEAR(output.probabilities.row(i).sum(), 1.0f, 1e-6f) << "row " << i;
    EXPECT_EQ(output.probabilities(i, i), 0.0f) << "a node is never its own parent";
    EXPECT_GT(output.probabilities.row(i).minCoeff(), -1e-12f);
  }
}

TEST_F(GtmTest, CustomMaskRestrictsTheSoftmaxSupport) {
  DynamicMask::Matrix allowed = DynamicMask::Matrix::Zero(5, 5);
  allowed(2, 0) = 1;
  allowed(2, 4) = 1;
  Gtm<double> sut(DynamicMask::from_matrix(allowed), 3);
  ASSERT_EQ(sut.mask().evaluated_rows(), std::vector<std::int32_t>{2});
  const Eigen::MatrixXd edges = one_hot_edges<double>({scene::kNoParent, 0, 1, 0, 3});
  const auto output = sut.forward(edges, 30.0);
  EXPECT_NEAR(output.probabilities(2, 0) + output.probabilities(2, 4), 1.0, 1e-15);
  EXPECT_EQ(output.probabilities(2, 1), 0.0);
  EXPECT_EQ(output.probabilities(2, 3), 0.0);
  const auto ref = reference_forward<double>(sut.layout(), sut.params(), sut.mask(), edges, 30.0);
  EXPECT_NEAR(output.probabilities(2, 4), ref.probabilities(2, 4), 1e-14);
}

TEST_F(GtmTest, HugeLogitsStillGiveFiniteProbabilities) {
  // A huge u2 bias makes every logit about 1e4: exp would overflow without the max shift.
  const auto scene = make_synthetic_scene(12, 2);
  Gtm<float> sut(DynamicMask::from_movable(scene.movable), 4);
  sut.blocks().u2_bias[0] = 1e4f;
  std::mt19937_64 rng(1);
  const auto& output = sut.forward(one_hot_edges<float>(scene.random_state(rng)), 0.0);
  EXPECT_TRUE(output.probabilities.allFinite());
}

TEST_F(GtmTest, LossIsMeanCrossEntropyOfEvaluatedRows) {
  const auto scene = make_synthetic_scene(15, 8);
  Gtm<double> sut(DynamicMask::from_movable(scene.movable), 21);
  std::mt19937_64 rng(4);
  const auto sample = scene.random_sample(rng);
  const Eigen::MatrixXd edges = one_hot_edges<double>(sample.before);
  sut.forward(edges, sample.time_min);
  const auto ref =
      reference_forward<double>(sut.layout(), sut.params(), sut.mask(), edges, sample.time_min);
  EXPECT_NEAR(sut.loss(sample.after), reference_loss(ref, sut.mask(), sample.after), 1e-12);
}

TEST_F(GtmTest, PredictedParentsAreTheFirstRowArgmax) {
  Eigen::MatrixXf probabilities(3, 3);
  probabilities << 0.0f, 0.0f, 0.0f,  // a root's copied row
      0.2f, 0.4f, 0.4f,               // tie: the first maximum wins
      0.7f, 0.3f, 0.0f;
  const scene::ParentVector expected = {scene::kNoParent, 1, 0};
  EXPECT_EQ(predicted_parents(probabilities), expected);
}

TEST_F(GtmTest, OneHotEdgesMarkEachParentAndLeaveRootsEmpty) {
  const Eigen::MatrixXd edges = one_hot_edges<double>({scene::kNoParent, 0, 1});
  Eigen::MatrixXd expected = Eigen::MatrixXd::Zero(3, 3);
  expected(1, 0) = 1.0;
  expected(2, 1) = 1.0;
  EXPECT_EQ(edges, expected);
}

TEST_F(GtmTest, FeaturesAreFiftyFourValuesEndingInTheTimeContext) {
  const auto scene = make_synthetic_scene(20, 3);
  Gtm<double> sut(DynamicMask::from_movable(scene.movable), 2);
  std::mt19937_64 rng(6);
  const auto& output = sut.forward(one_hot_edges<double>(scene.random_state(rng)), 95.0);
  ASSERT_EQ(output.features.size(), kFeatureLength);
  EXPECT_EQ(output.features.tail(kContext), time_context(95.0));
}

}  // namespace
}  // namespace streak::model
