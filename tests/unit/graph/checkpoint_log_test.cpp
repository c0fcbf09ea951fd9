// SPDX-License-Identifier: Apache-2.0
// CheckpointLog: checkpoints are kept from the newest one both consumers are through (the buffer
// committed its samples, the predictor answered its states); a restart continues at the oldest
// kept, read back from the file; a damaged file is an error naming it.
#include <fstream>

#include <gtest/gtest.h>

#include "dds_test_support.hpp"
#include "graph_checkpoint.hpp"

namespace streak::services {
namespace {

GraphCheckpoint at(std::uint64_t next_seq, std::uint64_t sample_seq, std::uint64_t state_seq) {
  GraphCheckpoint checkpoint;
  checkpoint.next_seq = next_seq;
  checkpoint.sample_seq = sample_seq;
  checkpoint.state_seq = state_seq;
  checkpoint.household = "household1";
  checkpoint.session = 1;
  checkpoint.home = {-1, 0, 0, 2};
  checkpoint.split = scene::Split::kTest;
  checkpoint.day = 7;
  checkpoint.n_sessions_ended = 1;
  checkpoint.counts["household0"] = {0, 2, 1, 200, 100, 300};
  return checkpoint;
}

TEST(CheckpointLogTest, ARestartContinuesWhereBothConsumersAreThrough) {
  testing::TempDir dir;
  const auto path = dir.path() / "graph-state.json";
  auto log = CheckpointLog::load(path);
  ASSERT_TRUE(log.ok()) << log.error().message;
  EXPECT_EQ(log->restart_point().next_seq, 1u);  // a fresh start

  ASSERT_TRUE(log->append(at(10, 50, 20), {1, 1}).ok());
  ASSERT_TRUE(log->append(at(20, 90, 40), {1, 1}).ok());
  EXPECT_EQ(log->size(), 3u);  // nobody is through anything yet
  EXPECT_EQ(log->restart_point().next_seq, 1u);

  // The buffer committed past both, the predictor only past the first's states.
  auto pruned = log->prune({100, 30});
  ASSERT_TRUE(pruned.ok());
  EXPECT_TRUE(*pruned);
  EXPECT_EQ(log->restart_point().next_seq, 10u);
  EXPECT_EQ(log->size(), 2u);
  pruned = log->prune({100, 30});
  ASSERT_TRUE(pruned.ok());
  EXPECT_FALSE(*pruned);

  auto reloaded = CheckpointLog::load(path);
  ASSERT_TRUE(reloaded.ok()) << reloaded.error().message;
  const GraphCheckpoint& restart = reloaded->restart_point();
  EXPECT_EQ(reloaded->size(), 1u);  // the newer ones are taken again as they are regenerated
  EXPECT_EQ(restart.next_seq, 10u);
  EXPECT_EQ(restart.sample_seq, 50u);
  EXPECT_EQ(restart.state_seq, 20u);
  EXPECT_EQ(restart.household, "household1");
  EXPECT_EQ(restart.home, (scene::ParentVector{-1, 0, 0, 2}));
  EXPECT_EQ(restart.split, scene::Split::kTest);
  EXPECT_EQ(restart.day, 7);
  EXPECT_EQ(restart.counts.at("household0").n_ticks, 300u);
}

TEST(CheckpointLogTest, ADamagedFileIsAnErrorNamingIt) {
  testing::TempDir dir;
  const auto path = dir.path() / "graph-state.json";
  std::ofstream(path) << "{\"format\": \"streak-graph-state\", \"vers";
  auto log = CheckpointLog::load(path);
  ASSERT_FALSE(log.ok());
  EXPECT_NE(log.error().message.find(path.string()), std::string::npos) << log.error().message;
  std::ofstream(path) << "{\"format\": \"streak-predict-state\", \"version\": 1}";
  log = CheckpointLog::load(path);
  ASSERT_FALSE(log.ok());
  EXPECT_NE(log.error().message.find("not a streak-graph-state state file"), std::string::npos)
      << log.error().message;
}

}  // namespace
}  // namespace streak::services
