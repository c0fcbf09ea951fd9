// SPDX-License-Identifier: Apache-2.0
// The learning options of issue 7, each against its definition: a loss weight scales the step's
// L_model gradient (not the penalty); replay placement and weighting give the documented orders
// and factors; the per-session Fisher rule has the gradient of the sum of one penalty per session;
// the Fisher over D_k only; Adam reset per session; the strategy presets.
#include <cmath>
#include <map>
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

TEST(ReplayWeightTest, FrequencyReplaysEachSampleByItsWeightAndWeighsEveryStepOne) {
  const auto fresh = keys(2, 40);
  std::vector<SessionSample> replay = keys(0, 6, 1.0f / 15);  // 1 / (beta (k - j + 1)), beta 5
  const auto newer = keys(1, 6, 1.0f / 10);
  replay.insert(replay.end(), newer.begin(), newer.end());
  const double total = 6.0 / 15 + 6.0 / 10;
  TrainingOrder sut = streak_order(fresh, replay, {.weighting = ReplayWeighting::kFrequency}, 3);
  TrainingOrder again = streak_order(fresh, replay, {.weighting = ReplayWeighting::kFrequency}, 3);
  // The Fisher's set: every sample once.
  EXPECT_EQ(sut.size(), 52u);
  std::map<SampleKey, double> mean_count;
  std::map<SampleKey, int> previous;
  bool epochs_differ = false;  // a new draw every epoch
  constexpr int kEpochs = 200;
  for (int epoch = 0; epoch < kEpochs; ++epoch) {
    const std::vector<SessionSample> order = sut.epoch(epoch);
    const std::vector<SessionSample>& repeat = again.epoch(epoch);
    ASSERT_EQ(order.size(), 52u) << "m = 12 replay steps every epoch";
    std::map<SampleKey, int> count;
    std::int32_t next_new = 0;
    for (std::size_t i = 0; i < order.size(); ++i) {
      EXPECT_EQ(order[i].weight, 1.0f);
      EXPECT_EQ(order[i].key, repeat[i].key) << "deterministic given the seed";
      if (order[i].key.session == 2) {
        EXPECT_EQ(order[i].key, fresh[static_cast<std::size_t>(next_new++)].key);
      } else {
        ++count[order[i].key];
      }
    }
    EXPECT_EQ(next_new, 40);
    for (const SessionSample& item : replay) {
      // Systematic resampling: floor or ceil of m w / sum w.
      const double expected = 12.0 * item.weight / total;
      const int seen = count[item.key];
      EXPECT_TRUE(seen == static_cast<int>(std::floor(expected)) ||
                  seen == static_cast<int>(std::ceil(expected)))
          << "epoch " << epoch << " session " << item.key.session << ": " << seen;
      mean_count[item.key] += seen / static_cast<double>(kEpochs);
    }
    epochs_differ |= epoch > 0 && count != previous;
    previous = count;
  }
  EXPECT_TRUE(epochs_differ);
  for (const SessionSample& item : replay) {
    // 0.8 and 1.2 expected draws per epoch for the older and the newer session.
    EXPECT_NEAR(mean_count[item.key], 12.0 * item.weight / total, 0.1) << item.key.session;
  }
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

// A penalty too small to matter must leave the training as it is: the Fisher pass and an active
// consolidation have no side effect on the model, its trainer or the order.
TEST_F(StrategyOptionTest, ANegligiblePenaltyTrainsAsNoPenalty) {
  StrategyConfig none = streak_config();
  none.consolidation.lambda = 0.0;
  StrategyConfig negligible = none;
  negligible.consolidation.lambda = 1e-30;
  negligible.consolidation.fisher_scale = FisherScale::kMeanOne;
  const Eigen::VectorXf without = run_two(none);
  const Eigen::VectorXf with = run_two(negligible);
  ASSERT_EQ(without.size(), with.size());
  EXPECT_LT((without - with).cwiseAbs().maxCoeff(), 1e-6f);
}

TEST_F(StrategyOptionTest, AMeanOneFisherIsTheRawFisherOverItsMean) {
  StrategyConfig raw_config = streak_config();
  StrategyConfig scaled_config = raw_config;
  scaled_config.consolidation.fisher_scale = FisherScale::kMeanOne;
  // Session 0 alone: the same theta^0, so the Fishers differ only by the scale.
  const auto sessions = testing::tiny_sessions();
  InMemoryStore raw_store;
  InMemoryStore scaled_store;
  StrategyRunner raw(testing::tiny_mask(), raw_config, raw_store);
  StrategyRunner scaled(testing::tiny_mask(), scaled_config, scaled_store);
  ASSERT_TRUE(raw.run_session(sessions).ok());
  ASSERT_TRUE(scaled.run_session(sessions).ok());
  const Eigen::VectorXd raw_fisher = raw.consolidation().fisher().cast<double>();
  const Eigen::VectorXd scaled_fisher = scaled.consolidation().fisher().cast<double>();
  ASSERT_GT(raw_fisher.mean(), 0.0);
  EXPECT_NEAR(scaled_fisher.mean(), 1.0, 1e-5);
  for (Eigen::Index i = 0; i < raw_fisher.size(); ++i) {
    ASSERT_NEAR(scaled_fisher[i], raw_fisher[i] / raw_fisher.mean(), 1e-5 * (1 + scaled_fisher[i]))
        << i;
  }
}

TEST(FisherScaleTest, OnlineEwcScalesEachNewFisherBeforeTheDecay) {
  Consolidation sut({.lambda = 1.0,
                     .fisher_mode = FisherMode::kOnline,
                     .gamma = 0.5,
                     .fisher_scale = FisherScale::kMeanOne});
  const Eigen::VectorXf params = Eigen::VectorXf::Zero(2);
  sut.consolidate(Eigen::Vector2f(1.0f, 3.0f), params);    // mean 2: (0.5, 1.5)
  sut.consolidate(Eigen::Vector2f(10.0f, 30.0f), params);  // 0.5 (0.5, 1.5) + (0.5, 1.5)
  EXPECT_FLOAT_EQ(sut.fisher()[0], 0.75f);
  EXPECT_FLOAT_EQ(sut.fisher()[1], 2.25f);
  Consolidation zero({.fisher_scale = FisherScale::kMeanOne});
  zero.consolidate(Eigen::VectorXf::Zero(2), params);
  EXPECT_EQ(zero.fisher(), Eigen::VectorXf::Zero(2)) << "nothing is important: F stays 0";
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
