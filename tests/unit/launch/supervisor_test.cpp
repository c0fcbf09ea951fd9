// SPDX-License-Identifier: Apache-2.0
// The launcher's supervisor: a crashed child is restarted with its command line until the
// restart budget is spent, then the run fails with the reason; a child that exits 0 is done; a
// child restarted on purpose (a peer it never authenticated) comes back though it exits 0.
#include "supervisor.hpp"

#include <fstream>
#include <thread>

#include <gtest/gtest.h>

#include "dds_test_support.hpp"

namespace streak::launch {
namespace {

constexpr auto kBackOff = std::chrono::milliseconds(10);

// Polls the supervisor until `done` or it fails (then the status), up to 30 s.
Status poll_until(Supervisor& supervisor, const std::function<bool()>& done) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (!done()) {
    if (auto polled = supervisor.poll(); !polled) return polled;
    if (std::chrono::steady_clock::now() > deadline) {
      return make_error(ErrorCode::kState, "timed out");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return ok_status();
}

TEST(SupervisorTest, ACrashingChildIsRestartedUntilTheBudgetIsSpent) {
  testing::TempDir dir;
  Supervisor supervisor(3, kBackOff);
  const auto log = dir.path() / "crash.log";
  ASSERT_TRUE(supervisor.start("crash", {"/bin/sh", "-c", "echo run; exit 3"}, log).ok());
  Status failed = poll_until(supervisor, [] { return false; });
  ASSERT_FALSE(failed.ok());
  EXPECT_NE(failed.error().message.find("exit code 3 after 3 restarts"), std::string::npos)
      << failed.error().message;
  EXPECT_EQ(supervisor.restarts("crash"), 3);
  // One log, appended to by every run.
  std::ifstream in(log);
  int runs = 0;
  for (std::string line; std::getline(in, line);) runs += line == "run" ? 1 : 0;
  EXPECT_EQ(runs, 4);
}

TEST(SupervisorTest, AKilledChildComesBackAndOneThatExitsZeroIsDone) {
  testing::TempDir dir;
  Supervisor supervisor(3, kBackOff);
  const auto marker = dir.path() / "second-run";
  // The first run waits to be killed; the second finds the marker and exits 0.
  const std::string script = "if [ -e '" + marker.string() + "' ]; then exit 0; fi; touch '" +
                             marker.string() + "'; exec sleep 60";
  ASSERT_TRUE(supervisor.start("service", {"/bin/sh", "-c", script}, dir.path() / "log").ok());
  ASSERT_TRUE(poll_until(supervisor, [&] { return std::filesystem::exists(marker); }).ok());
  supervisor.kill("service");
  ASSERT_TRUE(poll_until(supervisor, [&] { return supervisor.done("service"); }).ok());
  EXPECT_EQ(supervisor.restarts("service"), 1);
  EXPECT_EQ(supervisor.total_restarts(), 1);
}

TEST(SupervisorTest, AChildRestartedOnPurposeComesBackThoughItStopsCleanly) {
  testing::TempDir dir;
  Supervisor supervisor(3, kBackOff);
  const auto marker = dir.path() / "second-run";
  // SIGTERM ends `sleep` with 0 by the trap; the second run finds the marker and exits 0.
  const std::string script = "if [ -e '" + marker.string() + "' ]; then exit 0; fi; touch '" +
                             marker.string() + "'; trap 'exit 0' TERM; sleep 60 & wait";
  ASSERT_TRUE(supervisor.start("service", {"/bin/sh", "-c", script}, dir.path() / "log").ok());
  ASSERT_TRUE(poll_until(supervisor, [&] { return std::filesystem::exists(marker); }).ok());
  supervisor.restart("service", "a peer it never authenticated");
  ASSERT_TRUE(poll_until(supervisor, [&] { return supervisor.done("service"); }).ok());
  EXPECT_EQ(supervisor.restarts("service"), 1);
}

}  // namespace
}  // namespace streak::launch
