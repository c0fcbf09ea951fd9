// SPDX-License-Identifier: Apache-2.0
// The strategy driver on the tiny dataset: same seed -> bitwise identical weights; two sessions
// straight equal one session + checkpoint + resume + one session bit for bit (every strategy);
// STREAK's second session trains on D_1 plus M_0 with the penalty active (no Fisher pass when
// lambda = 0); the session loop reports every epoch; the checkpoint files round-trip; the GTM
// adapter returns the model's probabilities and runs through the shared evaluation.
#include "streak/learn/strategy.hpp"

#include <gtest/gtest.h>

#include "learn_fixture.hpp"
#include "streak/eval/evaluation.hpp"
#include "streak/learn/gtm_predictor.hpp"
#include "streak/model/edges.hpp"

namespace streak::learn {
namespace {

StrategyConfig config_for(Strategy strategy) {
  StrategyConfig config;
  config.strategy = strategy;
  config.n_epochs = 2;
  config.seed = 5;
  config.buffer.beta = 4.0;  // a buffer of a useful size on 2 tiny days
  return config;
}

const scene::Sample* lookup(const SampleKey& key) {
  const auto& households = testing::tiny_dataset().households;
  if (key.session < 0 || key.session >= static_cast<std::int32_t>(households.size()))
    return nullptr;
  return find_sample(households[static_cast<std::size_t>(key.session)], key);
}

class StrategyRunnerTest : public ::testing::TestWithParam<Strategy> {
 protected:
  StrategyRunnerTest() : sessions_(testing::tiny_sessions()) {}
  std::vector<std::vector<SessionSample>> sessions_;
};

TEST_P(StrategyRunnerTest, SameSeedGivesBitwiseIdenticalWeights) {
  InMemoryStore store_a, store_b;
  StrategyRunner sut(testing::tiny_mask(), config_for(GetParam()), store_a);
  StrategyRunner twin(testing::tiny_mask(), config_for(GetParam()), store_b);
  for (int k = 0; k < 2; ++k) {
    ASSERT_TRUE(sut.run_session(sessions_).ok());
    ASSERT_TRUE(twin.run_session(sessions_).ok());
  }
  EXPECT_TRUE(testing::bitwise_equal(sut.model().params(), twin.model().params()));
  EXPECT_TRUE(testing::bitwise_equal(sut.trainer().adam_state().m, twin.trainer().adam_state().m));
}

TEST_P(StrategyRunnerTest, ResumeAfterACheckpointGivesIdenticalWeights) {
  InMemoryStore straight_store;
  StrategyRunner straight(testing::tiny_mask(), config_for(GetParam()), straight_store);
  ASSERT_TRUE(straight.run_session(sessions_).ok());
  ASSERT_TRUE(straight.run_session(sessions_).ok());

  const auto dir = testing::fresh_temp_dir(std::string("resume_") + strategy_name(GetParam()));
  {
    InMemoryStore store;
    StrategyRunner first(testing::tiny_mask(), config_for(GetParam()), store);
    ASSERT_TRUE(first.run_session(sessions_).ok());
    auto checkpoint = first.checkpoint();
    ASSERT_TRUE(checkpoint.ok());
    ASSERT_TRUE(save_strategy_checkpoint(dir / "session_0", *checkpoint).ok());
  }
  auto loaded = load_strategy_checkpoint(dir / "session_0");
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  InMemoryStore store;
  StrategyRunner sut(testing::tiny_mask(), config_for(GetParam()), store);
  ASSERT_TRUE(sut.restore(*loaded, lookup).ok());
  EXPECT_EQ(sut.n_completed_sessions(), 1);
  ASSERT_TRUE(sut.run_session(sessions_).ok());

  EXPECT_TRUE(testing::bitwise_equal(sut.model().params(), straight.model().params()));
  EXPECT_TRUE(
      testing::bitwise_equal(sut.trainer().adam_state().v, straight.trainer().adam_state().v));
  EXPECT_EQ(sut.trainer().adam_state().step, straight.trainer().adam_state().step);
  EXPECT_TRUE(
      testing::bitwise_equal(sut.consolidation().fisher(), straight.consolidation().fisher()));
}

INSTANTIATE_TEST_SUITE_P(AllStrategies, StrategyRunnerTest,
                         ::testing::Values(Strategy::kFinetuned, Strategy::kJoint,
                                           Strategy::kStreak),
                         [](const ::testing::TestParamInfo<Strategy>& p) {
                           return std::string(strategy_name(p.param));
                         });

class StreakSessionTest : public ::testing::Test {
 protected:
  StreakSessionTest() : sessions_(testing::tiny_sessions()) {}
  std::vector<std::vector<SessionSample>> sessions_;
  InMemoryStore store_;
};

TEST_F(StreakSessionTest, SecondSessionTrainsOnNewDataPlusMemoryWithThePenalty) {
  StrategyRunner sut(testing::tiny_mask(), config_for(Strategy::kStreak), store_);
  auto first = sut.run_session(sessions_);
  ASSERT_TRUE(first.ok());
  EXPECT_EQ(first->n_replay_samples, 0);
  EXPECT_EQ(first->training.final_penalty, 0.0);
  ASSERT_TRUE(first->curation.has_value());
  const auto n0 = static_cast<std::int64_t>(sessions_[0].size());
  EXPECT_EQ(first->curation->n_kept, n0 / 4);
  EXPECT_TRUE(sut.consolidation().active());
  EXPECT_TRUE(testing::bitwise_equal(sut.consolidation().anchor(), sut.model().params()));

  auto second = sut.run_session(sessions_);
  ASSERT_TRUE(second.ok());
  EXPECT_EQ(second->n_replay_samples, n0 / 4);
  EXPECT_EQ(second->n_train_samples, static_cast<std::int64_t>(sessions_[1].size()) + n0 / 4);
  EXPECT_GT(second->training.final_penalty, 0.0);
  EXPECT_EQ(second->curation->sessions.size(), 2u);
  EXPECT_EQ(second->curation->sessions[0].n_kept, n0 / 8);
}

TEST_F(StreakSessionTest, WithoutThePenaltyNoFisherIsComputedAndReplayStillRuns) {
  StrategyConfig config = config_for(Strategy::kStreak);
  config.consolidation.lambda = 0.0;  // the default `streak` preset's choice
  StrategyRunner sut(testing::tiny_mask(), config, store_);
  auto first = sut.run_session(sessions_);
  ASSERT_TRUE(first.ok());
  EXPECT_EQ(first->fisher_seconds, 0.0);
  EXPECT_FALSE(sut.consolidation().active());
  EXPECT_FALSE(sut.checkpoint()->model.fisher.has_value());

  auto second = sut.run_session(sessions_);
  ASSERT_TRUE(second.ok());
  EXPECT_EQ(second->n_replay_samples, static_cast<std::int64_t>(sessions_[0].size()) / 4);
  EXPECT_EQ(second->training.final_penalty, 0.0);
}

TEST_F(StreakSessionTest, JointStartsFromScratchEverySession) {
  StrategyRunner sut(testing::tiny_mask(), config_for(Strategy::kJoint), store_);
  ASSERT_TRUE(sut.run_session(sessions_).ok());
  auto second = sut.run_session(sessions_);
  ASSERT_TRUE(second.ok());
  EXPECT_EQ(second->n_train_samples,
            static_cast<std::int64_t>(sessions_[0].size() + sessions_[1].size()));
  EXPECT_EQ(sut.trainer().adam_state().step, second->n_train_samples * 2);
}

TEST_F(StreakSessionTest, RestoreRejectsAnotherStrategysCheckpoint) {
  StrategyRunner finetuned(testing::tiny_mask(), config_for(Strategy::kFinetuned), store_);
  ASSERT_TRUE(finetuned.run_session(sessions_).ok());
  InMemoryStore other_store;
  StrategyRunner sut(testing::tiny_mask(), config_for(Strategy::kStreak), other_store);
  EXPECT_EQ(sut.restore(*finetuned.checkpoint(), lookup).error().code, ErrorCode::kValidation);
}

class SessionTrainingTest : public ::testing::Test {};

TEST_F(SessionTrainingTest, ReportsEveryEpochAndLowersTheLoss) {
  const auto sessions = testing::tiny_sessions();
  model::Gtm<float> gtm(testing::tiny_mask(), 2);
  model::GtmTrainer trainer(gtm);
  TrainingOrder order = TrainingOrder::fixed(sessions[0]);
  std::vector<EpochProgress> seen;
  const SessionTrainingResult sut =
      train_session(trainer, order, nullptr, 3, [&](const EpochProgress& p) { seen.push_back(p); });
  ASSERT_EQ(seen.size(), 3u);
  EXPECT_EQ(seen[2].epoch, 2);
  EXPECT_EQ(seen[2].eta_s, 0.0);
  EXPECT_EQ(seen[0].n_samples, static_cast<std::int64_t>(sessions[0].size()));
  EXPECT_EQ(sut.n_steps, 3 * static_cast<std::int64_t>(sessions[0].size()));
  EXPECT_LT(sut.epoch_loss[2], sut.epoch_loss[0]);
  EXPECT_EQ(trainer.adam_state().step, sut.n_steps);
}

class StrategyCheckpointTest : public ::testing::Test {};

TEST_F(StrategyCheckpointTest, RoundTripsModelStateAndMemoryListing) {
  const auto sessions = testing::tiny_sessions();
  InMemoryStore store;
  StrategyRunner runner(testing::tiny_mask(), config_for(Strategy::kStreak), store);
  ASSERT_TRUE(runner.run_session(sessions).ok());
  auto sut = runner.checkpoint();
  ASSERT_TRUE(sut.ok());
  sut->metadata = {{"household", "household0"}};
  const auto dir = testing::fresh_temp_dir("checkpoint_roundtrip");
  ASSERT_TRUE(save_strategy_checkpoint(dir / "session_0", *sut).ok());
  EXPECT_TRUE(std::filesystem::exists(dir / "session_0.ckpt"));
  auto loaded = load_strategy_checkpoint(dir / "session_0");
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  EXPECT_EQ(loaded->strategy, "streak");
  EXPECT_EQ(loaded->session, 0);
  EXPECT_EQ(loaded->metadata.value("household", ""), "household0");
  EXPECT_TRUE(testing::bitwise_equal(loaded->model.params, sut->model.params));
  ASSERT_TRUE(loaded->model.fisher.has_value());
  EXPECT_TRUE(testing::bitwise_equal(*loaded->model.fisher, *sut->model.fisher));
  ASSERT_EQ(loaded->memory.size(), sut->memory.size());
  for (std::size_t i = 0; i < sut->memory.size(); ++i) {
    EXPECT_EQ(loaded->memory[i].key, sut->memory[i].key);
    EXPECT_EQ(loaded->memory[i].rank, sut->memory[i].rank);
    EXPECT_DOUBLE_EQ(loaded->memory[i].weight, sut->memory[i].weight);
  }
  ASSERT_EQ(loaded->memory_sessions.size(), 1u);
  EXPECT_EQ(loaded->memory_sessions[0].n_source, static_cast<std::int64_t>(sessions[0].size()));
}

TEST_F(StrategyCheckpointTest, MissingFilesAreIoErrors) {
  const auto dir = testing::fresh_temp_dir("checkpoint_missing");
  EXPECT_EQ(load_strategy_checkpoint(dir / "session_3").error().code, ErrorCode::kIo);
}

class GtmPredictorTest : public ::testing::Test {};

TEST_F(GtmPredictorTest, StepReturnsTheModelsProbabilitiesAndEvaluatesLikeABaseline) {
  const auto& household = testing::tiny_dataset().households[0];
  model::Gtm<float> gtm(testing::tiny_mask(), 8);
  GtmPredictor sut(gtm, "streak");
  EXPECT_EQ(sut.name(), "streak");
  const scene::Sample& sample = household.test[0].samples[0];
  const Eigen::MatrixXf edges = model::one_hot_edges<float>(sample.before);
  const Eigen::MatrixXf out = sut.step(edges, sample.time_min);
  model::Gtm<float> twin(testing::tiny_mask(), 8);
  EXPECT_TRUE(out.isApprox(twin.forward(edges, sample.time_min).probabilities, 0.0f));
  const Eigen::MatrixXf mask = testing::tiny_dataset().vocabulary.dynamic_mask();
  const eval::EvaluationResult result = eval::evaluate_household(sut, household, 0, mask);
  EXPECT_EQ(result.predictor, "streak");
  ASSERT_EQ(result.by_lookahead.size(), 12u);
  EXPECT_EQ(result.by_lookahead[0].n_total(), result.n_samples * result.n_evaluated_nodes);
}

}  // namespace
}  // namespace streak::learn
