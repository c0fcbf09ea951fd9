// SPDX-License-Identifier: Apache-2.0
// Chaos: streak-launch runs the five services as processes on a private domain and, with
// --chaos SEED, SIGKILLs each of them once at a moment drawn from the seed; its supervisor
// restarts them. The run must end as an uninterrupted one does: the final weights and the memory
// equal the offline learning core's bit for bit, every sample stored exactly once, every state
// tick answered, each test-day tick by the model trained on its household, every day scored
// online once and each test day's score equal to the offline evaluation of its session's model.
// In live mode (streak-robot-sim as the robot, days and sessions by its clock; it is killed too)
// the same kills must leave the live sessions, the final weights and the memory those of the
// offline core fed the robot's script, and every closed day scored online once. STREAK_CHAOS_SEED
// replays a failing seed.
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "dds_test_support.hpp"
#include "launch_run.hpp"
#include "live_script.hpp"
#include "streak/dds/wire.hpp"
#include "streak/eval/evaluation.hpp"
#include "streak/learn/gtm_predictor.hpp"
#include "streak/learn/model_mask.hpp"
#include "streak/learn/strategy.hpp"
#include "streak/learn/strategy_checkpoint.hpp"
#include "streak/store/buffer_store.hpp"
#include "streak/store/score_store.hpp"
#include "synthetic_fixture.hpp"

namespace streak {
namespace {

using testing::Collector;
using testing::wait_until;

constexpr int kDomain = 166;
constexpr int kLiveDomain = 187;

std::uint64_t chaos_seed() {
  const char* text = std::getenv("STREAK_CHAOS_SEED");
  return text != nullptr ? std::strtoull(text, nullptr, 10) : 20261218;
}

// streak-launch unsecured with the chaos seed and `args` on `domain`; its log is returned after
// it ended with 0 and killed and restarted every one of `killed` once.
void run_chaos_launch(int domain, const testing::TempDir& dir, std::vector<std::string> args,
                      const std::vector<std::string>& killed, std::string& output) {
  const std::uint64_t seed = chaos_seed();
  std::printf("chaos seed %llu (replay with STREAK_CHAOS_SEED=%llu)\n",
              static_cast<unsigned long long>(seed), static_cast<unsigned long long>(seed));
  args.insert(args.begin(), {"--insecure", "--chaos", std::to_string(seed)});
  testing::LaunchRun run;
  testing::run_launch(domain, dir, args, run);
  if (::testing::Test::HasFatalFailure()) return;
  output = run.output;
  ASSERT_EQ(run.code.value_or(-1), 0) << output;
  EXPECT_NE(output.find(fmt::format("chaos kills {0} of {0}", killed.size())), std::string::npos)
      << output;
  for (const std::string& name : killed) {
    EXPECT_NE(output.find(fmt::format("restarted streak-{}", name)), std::string::npos)
        << name << " was not restarted\n"
        << output;
  }
}

TEST(ChaosTest, EveryServiceKilledOnceAndRestartedEndsAsTheUninterruptedRun) {
  testing::TempDir dir;
  auto dataset = testing::write_synthetic(dir.path() / "data", 3, 2, 1);
  ASSERT_TRUE(dataset.ok()) << dataset.error().message;

  auto probe = testing::loopback_context(kDomain, "probe");
  ASSERT_TRUE(probe);
  Collector<msg::GraphStatePubSubType> states(*probe, dds::topics::kGraphStates);
  Collector<msg::RelocationPredictionPubSubType> predictions(*probe, dds::topics::kPredictions);

  const std::filesystem::path out = dir.path() / "out";
  std::string output;
  run_chaos_launch(kDomain, dir, {"--realtime", "60000", "--chaos-window", "12"},
                   {"ingest", "graph", "buffer", "train", "predict"}, output);
  if (::testing::Test::HasFatalFailure()) return;
  EXPECT_NE(output.find(" 0 not by their session's model"), std::string::npos) << output;

  // The uninterrupted result.
  testing::OfflineLearning offline;
  testing::learn_offline(*dataset, testing::launch_config(), offline);
  if (::testing::Test::HasFatalFailure()) return;
  testing::expect_offline_result(out, dataset->households.size(), dataset->vocabulary.size(),
                                 offline);
  auto store = store::BufferStore::open(out / "buffer.db", dataset->vocabulary.size());
  ASSERT_TRUE(store.ok()) << store.error().message;

  // Every sample stored, once (the keys are the primary key, so a count equal to the dataset's
  // is every one of them).
  for (std::size_t k = 0; k < dataset->households.size(); ++k) {
    for (const auto split : {scene::Split::kTrain, scene::Split::kTest}) {
      const auto& days = split == scene::Split::kTrain ? dataset->households[k].train
                                                       : dataset->households[k].test;
      std::int64_t n = 0;
      for (const auto& day : days) n += static_cast<std::int64_t>(day.samples.size());
      auto stored = (*store)->count_samples(static_cast<std::int32_t>(k), split);
      ASSERT_TRUE(stored.ok());
      EXPECT_EQ(*stored, n) << "session " << k << " " << scene::split_name(split);
    }
  }

  // Every tick answered; a test-day tick by its session's model.
  std::map<std::tuple<std::string, int, std::int32_t, std::uint32_t>, std::int32_t> ticks;
  for (const auto& state : states.items()) {
    ticks[{state.household(), state.split(), state.day(), state.tick()}] = state.session();
  }
  std::set<std::tuple<std::string, int, std::int32_t, std::uint32_t>> answered;
  for (const auto& prediction : predictions.items()) {
    const auto key = std::make_tuple(prediction.household(), int{prediction.split()},
                                     prediction.day(), prediction.tick());
    const auto tick = ticks.find(key);
    ASSERT_NE(tick, ticks.end()) << "a prediction for a tick never published";
    answered.insert(key);
    if (prediction.split() == dds::split_octet(scene::Split::kTest)) {
      EXPECT_EQ(prediction.model_version(), static_cast<std::uint32_t>(tick->second + 1))
          << prediction.household() << " test day " << prediction.day() << " tick "
          << prediction.tick();
    }
  }
  EXPECT_EQ(answered.size(), ticks.size()) << "ticks never answered";
  EXPECT_GT(ticks.size(), 0u);

  // Every day scored online once (its samples' ticks, over the model versions that answered it),
  // and a test day as the offline evaluation of its session's model scores it.
  auto scores = store::ScoreStore::open(out / "predict-scores.db", dataset->vocabulary.size());
  ASSERT_TRUE(scores.ok()) << scores.error().message;
  auto day_scores = (*scores)->day_scores();
  ASSERT_TRUE(day_scores.ok()) << day_scores.error().message;
  std::map<std::tuple<std::string, scene::Split, std::int32_t>, std::int64_t> scored_ticks;
  std::map<std::string, std::vector<eval::OutcomeCounts>> test_counts;  // per household
  for (const eval::DayScore& score : *day_scores) {
    scored_ticks[{score.day.household, score.day.split, score.day.day}] += score.n_ticks;
    if (score.day.split != scene::Split::kTest) continue;
    std::vector<eval::OutcomeCounts>& sum = test_counts[score.day.household];
    sum.resize(score.by_lookahead.size());
    for (std::size_t k = 0; k < sum.size(); ++k) sum[k] += score.by_lookahead[k];
  }
  const Eigen::MatrixXf eval_mask = dataset->vocabulary.dynamic_mask();
  for (std::size_t k = 0; k < dataset->households.size(); ++k) {
    const scene::Household& household = dataset->households[k];
    for (const auto split : {scene::Split::kTrain, scene::Split::kTest}) {
      for (const auto& day : split == scene::Split::kTrain ? household.train : household.test) {
        EXPECT_EQ((scored_ticks[{household.name, split, day.index}]),
                  static_cast<std::int64_t>(day.samples.size()))
            << household.name << " " << scene::split_name(split) << " day " << day.index;
      }
    }
    auto checkpoint =
        learn::load_strategy_checkpoint(out / "checkpoints" / fmt::format("session_{}", k));
    ASSERT_TRUE(checkpoint.ok()) << checkpoint.error().message;
    model::Gtm<float> gtm(learn::model_mask(dataset->vocabulary), checkpoint->model.params);
    learn::GtmPredictor predictor(gtm, "streak");
    EXPECT_EQ(
        test_counts[household.name],
        eval::evaluate_household(predictor, household, static_cast<std::int32_t>(k), eval_mask)
            .by_lookahead)
        << household.name << "'s test days";
  }
}

TEST(ChaosTest, LiveModeEveryServiceKilledOnceLearnsTheRobotsDaysAsTheOfflineCore) {
  testing::TempDir dir;
  auto dataset = testing::write_synthetic(dir.path() / "data", 2, 4, 0);
  ASSERT_TRUE(dataset.ok()) << dataset.error().message;
  std::vector<scene::Household> sessions;
  testing::launcher_live_sessions(*dataset, dir.path() / "data", sessions);
  if (::testing::Test::HasFatalFailure()) return;
  ASSERT_EQ(sessions.size(), 5U);  // as LivePipelineTest: household0's 2 + 1, household1's 2

  const std::filesystem::path out = dir.path() / "out";
  std::string output;
  // Nine robot days at 40000 x real time: about 20 s, the kills within its first 15. The robot is
  // killed too: played again from its start, what ingest logged before is left out.
  run_chaos_launch(
      kLiveDomain, dir,
      {"--live", "--days-per-session", "2", "--robot-realtime", "40000", "--chaos-window", "15"},
      {"ingest", "graph", "buffer", "train", "predict", "robot-sim"}, output);
  if (::testing::Test::HasFatalFailure()) return;

  testing::OfflineLearning offline;
  testing::learn_sessions_offline(dataset->vocabulary, sessions, testing::launch_config(), offline);
  if (::testing::Test::HasFatalFailure()) return;
  testing::expect_offline_result(out, sessions.size(), dataset->vocabulary.size(), offline);

  // Every closed day scored online once: its samples' ticks, over the versions that answered.
  auto scores = store::ScoreStore::open(out / "predict-scores.db", dataset->vocabulary.size());
  ASSERT_TRUE(scores.ok()) << scores.error().message;
  auto day_scores = (*scores)->day_scores();
  ASSERT_TRUE(day_scores.ok()) << day_scores.error().message;
  std::map<std::pair<std::string, std::int32_t>, std::int64_t> scored_ticks;
  for (const eval::DayScore& score : *day_scores) {
    scored_ticks[{score.day.household, score.day.day}] += score.n_ticks;
  }
  for (const scene::Household& session : sessions) {
    for (const scene::Day& day : session.train) {
      EXPECT_EQ((scored_ticks[{session.name, day.index}]),
                static_cast<std::int64_t>(day.samples.size()))
          << session.name << " live day " << day.index;
    }
  }
}

}  // namespace
}  // namespace streak
