// SPDX-License-Identifier: Apache-2.0
// Test support only: streak-launch as its own process on a private domain over loopback, with
// the services as processes under its supervisor, and the check that its result is the offline
// learning core's. The test target defines STREAK_LAUNCH_EXE and STREAK_BUILD_DIR and links
// streak_child_process, streak_store and streak_learn.
#pragma once

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "child_process.hpp"
#include "dds_test_support.hpp"
#include "offline_learning.hpp"
#include "streak/learn/strategy.hpp"
#include "streak/learn/strategy_checkpoint.hpp"
#include "streak/store/buffer_store.hpp"

namespace streak::testing {

inline constexpr int kLaunchEpochs = 20;
inline constexpr std::uint64_t kLaunchSeed = 3;

// The services' default preset as streak-launch --epochs kLaunchEpochs --seed kLaunchSeed runs it.
inline learn::StrategyConfig launch_config() {
  learn::StrategyConfig config = *learn::strategy_preset("streak");
  config.n_epochs = kLaunchEpochs;
  config.seed = kLaunchSeed;
  return config;
}

struct LaunchRun {
  std::optional<int> code;  // empty: it had not ended after 600 s (it is then killed)
  std::string output;       // its log
};

// streak-launch on `domain` over loopback, out into dir/out, data from dir/data, kLaunchEpochs
// and kLaunchSeed, then `args`; waits for it to end and prints its summary lines.
inline void run_launch(int domain, const TempDir& dir, const std::vector<std::string>& args,
                       LaunchRun& run) {
  std::vector<std::string> command{STREAK_LAUNCH_EXE,
                                   "--bin",
                                   STREAK_BUILD_DIR,
                                   "--out",
                                   (dir.path() / "out").string(),
                                   "--data",
                                   (dir.path() / "data").string(),
                                   "--domain",
                                   std::to_string(domain),
                                   "--transport",
                                   "loopback",
                                   "--epochs",
                                   std::to_string(kLaunchEpochs),
                                   "--seed",
                                   std::to_string(kLaunchSeed)};
  command.insert(command.end(), args.begin(), args.end());
  const std::filesystem::path log = dir.path() / "launch.log";
  auto launch = launch::ChildProcess::spawn("launch", command, log);
  ASSERT_TRUE(launch.ok()) << launch.error().message;
  wait_until([&] { return (run.code = launch->poll()).has_value(); }, std::chrono::seconds(600));
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  run.output = text.str();
  for (const char* summary : {"restarts:", "pipeline done"}) {  // for the record
    const auto at = run.output.find(summary);
    if (at != std::string::npos) {
      std::printf("%s\n", run.output.substr(at, run.output.find('\n', at) - at).c_str());
    }
  }
}

// The final checkpoint's weights and the buffer's memory in out are the offline core's.
inline void expect_offline_result(const std::filesystem::path& out, std::size_t n_sessions,
                                  std::int32_t n_nodes, const OfflineLearning& offline) {
  auto final_checkpoint = learn::load_strategy_checkpoint(
      out / "checkpoints" / fmt::format("session_{}", n_sessions - 1));
  ASSERT_TRUE(final_checkpoint.ok()) << final_checkpoint.error().message;
  const Eigen::VectorXf& expected = offline.runner->model().params();
  const Eigen::VectorXf& weights = final_checkpoint->model.params;
  ASSERT_EQ(weights.size(), expected.size());
  EXPECT_TRUE((weights.array() == expected.array()).all())
      << "max |difference| " << (weights - expected).cwiseAbs().maxCoeff();
  auto store = store::BufferStore::open(out / "buffer.db", n_nodes);
  ASSERT_TRUE(store.ok()) << store.error().message;
  expect_same_memory(offline.memory, **store);
}

}  // namespace streak::testing
