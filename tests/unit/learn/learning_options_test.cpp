// SPDX-License-Identifier: Apache-2.0
// The learning options of issue 7, each against its definition: a loss weight scales the step's
// L_model gradient (not the penalty); replay placement and weighting give the documented orders
// and factors; the per-session Fisher rule has the gradient of the sum of one penalty per session;
// the Fisher over D_k only; Adam reset per session; the strategy presets.
#include <cmath>
#include <random>
#include <set>

#include <gtest/gtest.h>

#include "learn_fixture.hpp"
#include "streak/learn/consolidation.hpp"
#include "streak/learn/strategy.hpp"
#include "streak/learn/training_order.hpp"
#include "streak/model/edges.hpp"
#include "streak/model/trainer.hpp"

namespace streak::learn {
namespace {

std::vector<SessionSample> keys(std::int32_t session, std::int32_t n, float weight = 1.0f) {
  std::vector<SessionSample> samples;
  for (std::int32_t i = 0; i < n; ++i) {
    samples.push_back(SessionSample{{session, i / 10, i % 10}, nullptr, weight});
  }
  return samples;
}

TrainingOrder streak_order(std::span<const SessionSample> fresh,
                           std::span<const SessionSample> replay, ReplayConfig config,
                           std::uint64_t seed = 1) {
  return build_training_order({.strategy = Strategy::kStreak,
                               .new_samples = fresh,
                               .replay = replay,
                               .seed = seed,
                               .replay_config = config});
}

TEST(LossWeightTest, AWeightScalesTheDataGradientButNotThePenalty) {
  const auto sessions = testing::tiny_sessions();
  const scene::Sample& sample = *sessions[0][5].sample;
  model::Gtm<float> plain_model(testing::tiny_mask(), 4);
  model::Gtm<float> weighted_model(testing::tiny_mask(), 4);
  model::GtmTrainer plain(plain_model);
  model::GtmTrainer weighted(weighted_model);
  const Eigen::VectorXf extra = Eigen::VectorXf::Constant(plain_model.n_params(), 0.25f);
  Eigen::VectorXf seen_by_extra;
  const auto add_extra = [&](const Eigen::VectorXf&, Eigen::VectorXf& grad) {
    seen_by_extra = grad;
    grad += extra;
  };
  plain.compute_gradient(sample);
  const Eigen::VectorXf data_gradient = plain.gradient();
  weighted.train_step(sample, add_extra, 2.5f);
  // The callback sees 2.5 x the data gradient; the update used 2.5 g + extra.
  for (Eigen::Index i = 0; i < data_gradient.size(); ++i) {
    ASSERT_FLOAT_EQ(seen_by_extra[i], 2.5f * data_gradient[i]) << i;
  }
  plain.gradient() = 2.5f * data_gradient + extra;
  plain.apply_gradient();
  EXPECT_TRUE(testing::bitwise_equal(plain_model.params(), weighted_model.params()));
}

TEST(LossWeightTest, WeightOneIsBitwiseTheUnweightedStep) {
  const auto sessions = testing::tiny_sessions();
  model::Gtm<float> a(testing::tiny_mask(), 9);
  model::Gtm<float> b(testing::tiny_mask(), 9);
  model::GtmTrainer ta(a);
  model::GtmTrainer tb(b);
  for (int s = 0; s < 5; ++s) {
    ta.train_step(*sessions[0][static_cast<std::size_t>(s)].sample);
    tb.train_step(*sessions[0][static_cast<std::size_t>(s)].sample, {}, 1.0f);
  }
  EXPECT_TRUE(testing::bitwise_equal(a.params(), b.params()));
}

TEST(ReplayOrderTest, BlockPlacesTheMemoryAfterTheNewSessionEveryEpoch) {
  const auto fresh = keys(2, 5);
  std::vector<SessionSample> replay = keys(1, 2);
  const auto older = keys(0, 1);
  replay.insert(replay.end(), older.begin(), older.end());
  TrainingOrder sut = streak_order(fresh, replay, {.placement = ReplayPlacement::kBlock});
  for (std::int32_t epoch = 0; epoch < 2; ++epoch) {
    const auto& order = sut.epoch(epoch);
    ASSERT_EQ(order.size(), 8u);
    for (std::size_t i = 0; i < 5; ++i) EXPECT_EQ(order[i].key, fresh[i].key);
    EXPECT_EQ(order[5].key.session, 0);  // memory in key order: oldest session first
    EXPECT_EQ(order[6].key.session, 1);
    EXPECT_EQ(order[7].key.session, 1);
  }
}

TEST(ReplayOrderTest, ShuffledIsANewSeededPermutationOfTheUnionEveryEpoch) {
  const auto fresh = keys(2, 30);
  const auto replay = keys(0, 10);
  TrainingOrder sut = streak_order(fresh, replay, {.placement = ReplayPlacement::kShuffled}, 7);
  TrainingOrder again = streak_order(fresh, replay, {.placement = ReplayPlacement::kShuffled}, 7);
  const std::vector<SessionSample> first = sut.epoch(0);
  const std::vector<SessionSample> second = sut.epoch(1);
  ASSERT_EQ(first.size(), 40u);
  std::set<SampleKey> all;
  for (const auto& s : first) all.insert(s.key);
  EXPECT_EQ(all.size(), 40u);
  bool differs = false;
  for (std::size_t i = 0; i < first.size(); ++i) differs |= first[i].key != second[i].key;
  EXPECT_TRUE(differs);
  const auto& repeat = again.epoch(0);
  for (std::size_t i = 0; i < first.size(); ++i) EXPECT_EQ(first[i].key, repeat[i].key);
}

TEST(ReplayWeightTest, NoneBufferAndBalancedGiveTheDocumentedFactors) {
  const auto fresh = keys(1, 40);
  const auto replay = keys(0, 10, 0.1f);  // the buffer's 1 / (beta (k - j + 1))
  const auto factors = [&](ReplayWeighting weighting) {
    TrainingOrder order = streak_order(fresh, replay, {.weighting = weighting});
    std::pair<std::set<float>, std::set<float>> seen;  // new, replay
    for (const auto& s : order.epoch(0))
      (s.key.session == 1 ? seen.first : seen.second).insert(s.weight);
    return seen;
  };
  EXPECT_EQ(factors(ReplayWeighting::kNone),
            (std::pair<std::set<float>, std::set<float>>{{1.0f}, {1.0f}}));
  EXPECT_EQ(factors(ReplayWeighting::kBuffer),
            (std::pair<std::set<float>, std::set<float>>{{1.0f}, {0.1f}}));
  // b = m / (n + m) = 0.2: new m / n = 0.25, replay n / m = 4; the epoch's weights sum to n + m.
  EXPECT_EQ(factors(ReplayWeighting::kBalanced),
            (std::pair<std::set<float>, std::set<float>>{{0.25f}, {4.0f}}));
  TrainingOrder balanced = streak_order(fresh, replay, {.weighting = ReplayWeighting::kBalanced});
  double total = 0.0;
  for (const auto& s : balanced.epoch(0)) total += s.weight;
  EXPECT_DOUBLE_EQ(total, 50.0);
}

TEST(ReplayWeightTest, OtherStrategiesTrainEverySampleAtWeightOne) {
  const auto fresh = keys(1, 4, 0.5f);
  const auto history = keys(0, 4, 0.5f);
  TrainingOrder finetuned =
      build_training_order({.strategy = Strategy::kFinetuned, .new_samples = fresh});
  TrainingOrder joint = build_training_order(
      {.strategy = Strategy::kJoint, .new_samples = fresh, .history = history});
  for (const auto& s : finetuned.epoch(0)) EXPECT_EQ(s.weight, 1.0f);
  for (const auto& s : joint.epoch(0)) EXPECT_EQ(s.weight, 1.0f);
}

class FisherRuleTest : public ::testing::Test {
 protected:
  static Eigen::VectorXf random_vector(std::mt19937& rng, float lo, float hi) {
    std::uniform_real_distribution<float> u(lo, hi);
    Eigen::VectorXf v(kParams);
    for (Eigen::Index i = 0; i < kParams; ++i) v[i] = u(rng);
    return v;
  }
  static constexpr Eigen::Index kParams = 64;
  std::mt19937 rng_{5};
};

TEST_F(FisherRuleTest, PerSessionHasTheGradientOfOnePenaltyPerSession) {
  const double lambda = 3.0;
  Consolidation sut({.lambda = lambda, .fisher_mode = FisherMode::kPerSession});
  std::vector<Eigen::VectorXf> fishers, anchors;
  for (int j = 0; j < 3; ++j) {
    fishers.push_back(random_vector(rng_, 0.0f, 1.0f));
    anchors.push_back(random_vector(rng_, -1.0f, 1.0f));
    fishers.back()[0] = 0.0f;  // a coordinate no session cares about
    sut.consolidate(fishers.back(), anchors.back());
  }
  const Eigen::VectorXf params = random_vector(rng_, -1.0f, 1.0f);
  Eigen::VectorXf grad = Eigen::VectorXf::Zero(kParams);
  sut.add_gradient(params, grad);
  for (Eigen::Index i = 0; i < kParams; ++i) {
    double expected = 0.0;  // d/dtheta sum_j (lambda / 2) F_j (theta - a_j)^2
    for (int j = 0; j < 3; ++j) expected += lambda * fishers[j][i] * (params[i] - anchors[j][i]);
    EXPECT_NEAR(grad[i], expected, 1e-5 * (1.0 + std::abs(expected))) << i;
  }
  EXPECT_EQ(sut.anchor()[0], anchors.back()[0]);  // F = 0: the newest anchor
  EXPECT_EQ(*parse_fisher_mode("per-session"), FisherMode::kPerSession);
}

TEST_F(FisherRuleTest, PerSessionPenaltyDiffersFromTheSumByAConstant) {
  Consolidation sut({.lambda = 2.0, .fisher_mode = FisherMode::kPerSession});
  const Eigen::VectorXf f0 = random_vector(rng_, 0.0f, 1.0f), a0 = random_vector(rng_, -1, 1);
  const Eigen::VectorXf f1 = random_vector(rng_, 0.0f, 1.0f), a1 = random_vector(rng_, -1, 1);
  sut.consolidate(f0, a0);
  sut.consolidate(f1, a1);
  const auto sum_of_penalties = [&](const Eigen::VectorXf& p) {
    const Eigen::ArrayXd d0 = (p - a0).cast<double>().array(), d1 = (p - a1).cast<double>().array();
    return (f0.cast<double>().array() * d0.square() + f1.cast<double>().array() * d1.square())
        .sum();
  };
  const Eigen::VectorXf p = random_vector(rng_, -1, 1), q = random_vector(rng_, -1, 1);
  EXPECT_NEAR(sut.penalty(p) - sut.penalty(q), sum_of_penalties(p) - sum_of_penalties(q), 1e-4);
}

class StrategyOptionTest : public ::testing::Test {
 protected:
  static StrategyConfig streak_config() {
    StrategyConfig config = *strategy_preset("streak-paper");
    config.n_epochs = 1;
    config.buffer.beta = 4.0;
    return config;
  }
  // Runs two sessions of the tiny dataset; returns the final parameters.
  static Eigen::VectorXf run_two(const StrategyConfig& config, StrategyRunner** keep = nullptr) {
    static InMemoryStore store;
    static std::unique_ptr<StrategyRunner> runner;
    runner = std::make_unique<StrategyRunner>(testing::tiny_mask(), config, store);
    const auto sessions = testing::tiny_sessions();
    EXPECT_TRUE(runner->run_session(sessions).ok());
    EXPECT_TRUE(runner->run_session(sessions).ok());
    if (keep != nullptr) *keep = runner.get();
    return runner->model().params();
  }
};

TEST_F(StrategyOptionTest, FisherOverNewSamplesIsTheFisherOfDkAlone) {
  StrategyConfig config = streak_config();
  config.consolidation.fisher_data = FisherData::kNewSamples;
  StrategyRunner* runner = nullptr;
  run_two(config, &runner);
  const auto sessions = testing::tiny_sessions();
  const Eigen::VectorXf expected = compute_fisher(runner->model(), sessions[1]);
  EXPECT_TRUE(testing::bitwise_equal(runner->consolidation().fisher(), expected));
}

TEST_F(StrategyOptionTest, AdamResetStartsEverySessionWithFreshMoments) {
  const auto sessions = testing::tiny_sessions();
  for (const bool reset : {false, true}) {
    StrategyConfig config = streak_config();
    config.reset_adam = reset;
    InMemoryStore store;
    StrategyRunner runner(testing::tiny_mask(), config, store);
    const auto ls0 = runner.run_session(sessions);
    const auto ls1 = runner.run_session(sessions);
    ASSERT_TRUE(ls0.ok() && ls1.ok());
    // Steps Adam has counted: LS1's alone after a reset, both sessions' otherwise.
    const std::int64_t expected = ls1->training.n_steps + (reset ? 0 : ls0->training.n_steps);
    EXPECT_EQ(runner.trainer().adam_state().step, expected) << "reset " << reset;
  }
}

TEST_F(StrategyOptionTest, EveryOptionChangesTheTrainedWeights) {
  const Eigen::VectorXf paper = run_two(streak_config());
  std::vector<StrategyConfig> variants(7, streak_config());
  variants[0].replay.weighting = ReplayWeighting::kBuffer;
  variants[1].replay.weighting = ReplayWeighting::kBalanced;
  variants[2].replay.placement = ReplayPlacement::kBlock;
  variants[3].replay.placement = ReplayPlacement::kShuffled;
  variants[4].buffer.selection = SelectionRule::kStratified;
  variants[5].reset_adam = true;
  variants[6].replay.distill = 1.0;
  for (std::size_t v = 0; v < variants.size(); ++v) {
    EXPECT_FALSE(testing::bitwise_equal(run_two(variants[v]), paper)) << "variant " << v;
  }
}

TEST(StrategyPresetTest, NamesMapToTheirLearnersAndUnknownNamesAreRefused) {
  EXPECT_EQ(strategy_preset("finetuned")->strategy, Strategy::kFinetuned);
  EXPECT_EQ(strategy_preset("complete")->strategy, Strategy::kJoint);
  const StrategyConfig chosen = *strategy_preset("streak");
  EXPECT_EQ(chosen.strategy, Strategy::kStreak);
  EXPECT_EQ(chosen.buffer.selection, SelectionRule::kStratified);
  EXPECT_EQ(chosen.buffer.beta, 5.0);
  EXPECT_EQ(chosen.consolidation.lambda, 0.0);
  EXPECT_FALSE(chosen.reset_adam);
  const StrategyConfig paper = *strategy_preset("streak-paper");
  EXPECT_EQ(paper.consolidation.lambda, 200.0);
  EXPECT_EQ(paper.buffer.beta, 10.0);
  EXPECT_EQ(paper.buffer.selection, SelectionRule::kMeanFeature);
  EXPECT_EQ(paper.replay.weighting, ReplayWeighting::kNone);
  EXPECT_FALSE(paper.reset_adam);
  EXPECT_EQ(strategy_preset("ewc").error().code, ErrorCode::kConfig);
}

}  // namespace
}  // namespace streak::learn
