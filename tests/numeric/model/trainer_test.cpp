// SPDX-License-Identifier: Apache-2.0
// GtmTrainer: bitwise determinism of initialisation and training, the loss falling on a tiny
// repeated sample, and the extra-gradient hook (the EWC penalty's entry point).
#include "streak/model/trainer.hpp"

#include <cstring>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "streak/model/edges.hpp"
#include "synthetic_scene.hpp"

namespace streak::model {
namespace {

using testing::make_synthetic_scene;

bool bitwise_equal(const Eigen::VectorXf& a, const Eigen::VectorXf& b) {
  return a.size() == b.size() &&
         std::memcmp(a.data(), b.data(), sizeof(float) * static_cast<std::size_t>(a.size())) == 0;
}

class GtmTrainerTest : public ::testing::Test {
 protected:
  GtmTrainerTest() : scene_(make_synthetic_scene(108, 17)) {
    std::mt19937_64 rng(23);
    for (int k = 0; k < 6; ++k) samples_.push_back(scene_.random_sample(rng));
  }
  DynamicMask mask() const { return DynamicMask::from_movable(scene_.movable); }

  testing::SyntheticScene scene_;
  std::vector<scene::Sample> samples_;
};

TEST_F(GtmTrainerTest, SameSeedGivesBitwiseEqualWeights) {
  const Gtm<float> first(mask(), 1234);
  const Gtm<float> second(mask(), 1234);
  const Gtm<float> other(mask(), 1235);
  EXPECT_TRUE(bitwise_equal(first.params(), second.params()));
  EXPECT_FALSE(bitwise_equal(first.params(), other.params()));
}

TEST_F(GtmTrainerTest, SameTrainingGivesBitwiseEqualWeights) {
  Gtm<float> first(mask(), 77);
  Gtm<float> second(mask(), 77);
  GtmTrainer sut(first);
  GtmTrainer twin(second);
  for (int epoch = 0; epoch < 2; ++epoch) {
    for (const auto& sample : samples_) {
      const float loss = sut.train_step(sample);
      EXPECT_EQ(loss, twin.train_step(sample));
    }
  }
  EXPECT_TRUE(bitwise_equal(first.params(), second.params()));
  EXPECT_TRUE(bitwise_equal(sut.adam_state().m, twin.adam_state().m));
  EXPECT_TRUE(bitwise_equal(sut.adam_state().v, twin.adam_state().v));
  EXPECT_EQ(sut.adam_state().step, 12);
}

TEST_F(GtmTrainerTest, RepeatedSampleDrivesTheLossDown) {
  Gtm<float> model(mask(), 5);
  GtmTrainer sut(model);
  const float first = sut.train_step(samples_[0]);
  float last = first;
  for (int step = 0; step < 150; ++step) last = sut.train_step(samples_[0]);
  EXPECT_LT(last, 0.2f * first) << "first " << first << " last " << last;
  model.forward(one_hot_edges<float>(samples_[0].before), samples_[0].time_min);
  EXPECT_EQ(model.predicted_parents(), samples_[0].after) << "the sample is learnt by heart";
}

TEST_F(GtmTrainerTest, ComputeGradientLeavesTheParametersAlone) {
  Gtm<float> model(mask(), 9);
  const Eigen::VectorXf before = model.params();
  GtmTrainer sut(model);
  const float loss = sut.compute_gradient(samples_[1]);
  EXPECT_GT(loss, 0.0f);
  EXPECT_TRUE(bitwise_equal(model.params(), before));
  EXPECT_GT(sut.gradient().cwiseAbs().maxCoeff(), 0.0f);
}

TEST_F(GtmTrainerTest, ExtraGradientIsAddedBeforeTheUpdate) {
  // A quadratic pull towards zero, 0.5 |theta|^2, added by the hook, equals doing it by hand.
  Gtm<float> hooked(mask(), 3);
  Gtm<float> manual(mask(), 3);
  GtmTrainer sut(hooked);
  GtmTrainer by_hand(manual);
  const auto pull = [](const Eigen::VectorXf& params, Eigen::VectorXf& grad) { grad += params; };
  sut.train_step(samples_[2], pull);
  by_hand.compute_gradient(samples_[2]);
  by_hand.gradient() += manual.params();
  by_hand.apply_gradient();
  EXPECT_TRUE(bitwise_equal(hooked.params(), manual.params()));
}

}  // namespace
}  // namespace streak::model
