// SPDX-License-Identifier: Apache-2.0
// Crash and restart: the services run as separate processes over loopback on a private domain.
// The buffer service is SIGKILLed in the middle of a session's stream and restarted on its
// database; the trainer is SIGKILLed during training and restarted on its checkpoints. The final
// memory and weights must equal those of an uninterrupted run (the offline learning core, which
// the in-process pipeline test shows the uninterrupted pipeline equals bit for bit).
#include <thread>

#include "child_process.hpp"
#include "dds_test_support.hpp"
#include "offline_learning.hpp"
#include "streak/learn/strategy.hpp"
#include "streak/learn/strategy_checkpoint.hpp"
#include "streak/scene/dataset.hpp"
#include "streak/store/buffer_store.hpp"
#include "synthetic_fixture.hpp"

namespace streak {
namespace {

using testing::Collector;
using testing::wait_until;

constexpr int kDomain = 124;
constexpr int kEpochs = 30;
constexpr std::uint64_t kSeed = 5;

class RestartTest : public ::testing::Test {
 protected:
  void SetUp() override {
    auto dataset = testing::write_synthetic(data_dir(), 3, 2, 1);
    ASSERT_TRUE(dataset.ok()) << dataset.error().message;
    dataset_ = std::move(*dataset);
  }

  std::filesystem::path data_dir() const { return dir_.path() / "data"; }
  std::string db() const { return (dir_.path() / "buffer.db").string(); }
  std::string checkpoints() const { return (dir_.path() / "checkpoints").string(); }

  launch::ChildProcess start(const std::string& name, const char* exe,
                             std::vector<std::string> args) {
    std::vector<std::string> argv{exe};
    argv.insert(argv.end(), args.begin(), args.end());
    for (const char* arg : {"--domain", "124", "--transport", "loopback"}) argv.emplace_back(arg);
    auto child = launch::ChildProcess::spawn(
        name, argv, dir_.path() / (name + "-" + std::to_string(++n_started_) + ".log"));
    EXPECT_TRUE(child.ok());
    return std::move(*child);
  }
  launch::ChildProcess start_buffer() {
    return start("buffer", STREAK_BUFFER_EXE,
                 {"--data", data_dir().string(), "--db", db(), "--seed", std::to_string(kSeed)});
  }
  launch::ChildProcess start_train() {
    return start("train", STREAK_TRAIN_EXE,
                 {"--data", data_dir().string(), "--checkpoints", checkpoints(), "--epochs",
                  std::to_string(kEpochs), "--seed", std::to_string(kSeed)});
  }

  testing::TempDir dir_;
  scene::Dataset dataset_;
  int n_started_ = 0;
};

TEST_F(RestartTest, KilledBufferAndTrainerResumeToTheUninterruptedResult) {
  auto probe = testing::loopback_context(kDomain, "probe");
  ASSERT_TRUE(probe);
  Collector<msg::TrainingSamplePubSubType> samples(*probe, dds::topics::kSamples);
  Collector<msg::ModelSnapshotPubSubType> snapshots(*probe, dds::topics::kModelSnapshots);
  Collector<msg::TrainingProgressPubSubType> progress(*probe, dds::topics::kTrainingProgress);

  auto buffer = start_buffer();
  auto train = start_train();
  // No predictor here: the graph service need not wait for one.
  auto graph =
      start("graph", STREAK_GRAPH_EXE, {"--data", data_dir().string(), "--state-window", "0"});
  // About two seconds per household's training days, so the buffer dies mid-session.
  auto ingest = start("ingest", STREAK_INGEST_EXE,
                      {"--data", data_dir().string(), "--realtime", "60000", "--await-model",
                       "--wait-readers", "1"});

  // SIGKILL the buffer once session 0's stream is under way, and restart it on its database.
  ASSERT_TRUE(wait_until([&] { return samples.size() >= 40; }));
  buffer.kill_now();
  const std::size_t seen_at_kill = samples.size();
  buffer = start_buffer();

  // SIGKILL the trainer during session 1's training, and restart it on its checkpoints.
  auto in_session_1 = [&] {
    for (const auto& p : progress.items()) {
      if (p.session() == 1 && p.epoch() >= 3) return true;
    }
    return false;
  };
  ASSERT_TRUE(wait_until(in_session_1, std::chrono::seconds(120)));
  train.kill_now();
  train = start_train();

  ASSERT_TRUE(wait_until(
      [&] {
        for (const auto& s : snapshots.items()) {
          if (s.version() == 3) return true;
        }
        return false;
      },
      std::chrono::seconds(180)));
  auto curated = [&] {
    auto store = store::BufferStore::open(db(), dataset_.vocabulary.size());
    if (!store) return false;
    auto log = (*store)->memory_log();
    return log.ok() && !log->empty() && log->back().after_session == 2;
  };
  ASSERT_TRUE(wait_until(curated, std::chrono::seconds(60)));
  EXPECT_LT(seen_at_kill, samples.size()) << "the buffer was not killed mid-stream";
  EXPECT_EQ(ingest.stop(), 0);
  EXPECT_EQ(graph.stop(), 0);
  EXPECT_EQ(train.stop(), 0);
  EXPECT_EQ(buffer.stop(), 0);

  // The uninterrupted result: the services' default preset.
  learn::StrategyConfig config = *learn::strategy_preset("streak");
  config.n_epochs = kEpochs;
  config.seed = kSeed;
  testing::OfflineLearning offline;
  testing::learn_offline(dataset_, config, offline);
  if (HasFatalFailure()) return;
  const Eigen::VectorXf& expected = offline.runner->model().params();
  auto final_checkpoint =
      learn::load_strategy_checkpoint(dir_.path() / "checkpoints" / "session_2");
  ASSERT_TRUE(final_checkpoint.ok()) << final_checkpoint.error().message;
  const Eigen::VectorXf& weights = final_checkpoint->model.params;
  ASSERT_EQ(weights.size(), expected.size());
  EXPECT_TRUE((weights.array() == expected.array()).all())
      << "max |difference| " << (weights - expected).cwiseAbs().maxCoeff();

  auto store = store::BufferStore::open(db(), dataset_.vocabulary.size());
  ASSERT_TRUE(store.ok());
  testing::expect_same_memory(offline.memory, **store);
}

}  // namespace
}  // namespace streak
