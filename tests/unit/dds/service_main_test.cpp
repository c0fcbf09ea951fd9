// SPDX-License-Identifier: Apache-2.0
// The executables' shared main: a usage error exits 2 (not CLI11's 105-114), --help exits 0, a
// failed body exits 1 (2 for a configuration error), and STREAK_DOMAIN_ID goes through the
// --domain flag's conversion and range check, so a bad value is a usage error, never domain 0.
#include "streak/dds/service_main.hpp"

#include <cstdlib>
#include <functional>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

namespace streak::dds {
namespace {

// run_main on `args` (after the program name) with the common options, body seeing them parsed.
int run_with(std::vector<std::string> args, const std::function<Status(CommonOptions&)>& body) {
  CLI::App app{"test", "streak-test"};
  CommonOptions options;
  add_common_options(app, options, "test", "echo");
  args.insert(args.begin(), "streak-test");
  std::vector<char*> argv;
  for (std::string& arg : args) argv.push_back(arg.data());
  return run_main(app, static_cast<int>(argv.size()), argv.data(), [&] { return body(options); });
}

// run_with a body returning `result`; *ran says whether the body ran, *domain the domain it saw.
int run(std::vector<std::string> args, bool* ran = nullptr, int* domain = nullptr,
        Status result = ok_status()) {
  return run_with(std::move(args), [&](CommonOptions& options) {
    if (ran != nullptr) *ran = true;
    if (domain != nullptr) *domain = options.dds.domain_id;
    return result;
  });
}

class ServiceMainTest : public ::testing::Test {
 protected:
  void TearDown() override {
    unsetenv("STREAK_DOMAIN_ID");
    unsetenv("STREAK_NAMING");
  }
};

TEST_F(ServiceMainTest, UsageErrorsExitTwoAndHelpZero) {
  bool ran = false;
  EXPECT_EQ(run({"--domain", "999"}, &ran), 2);
  EXPECT_EQ(run({"--no-such-flag"}, &ran), 2);
  EXPECT_EQ(run({"--help"}, &ran), 0);
  EXPECT_FALSE(ran);
}

TEST_F(ServiceMainTest, AFailedBodyExitsOneAndABadConfigurationTwo) {
  EXPECT_EQ(run({}, nullptr, nullptr, make_error(ErrorCode::kIo, "disk full")), 1);
  EXPECT_EQ(run({}, nullptr, nullptr, make_error(ErrorCode::kConfig, "bad flag value")), 2);
  EXPECT_EQ(run({}), 0);
}

TEST_F(ServiceMainTest, TheDomainComesFromTheEnvironmentWithTheFlagsChecks) {
  int domain = -1;
  setenv("STREAK_DOMAIN_ID", "7", 1);
  EXPECT_EQ(run({}, nullptr, &domain), 0);
  EXPECT_EQ(domain, 7);
  EXPECT_EQ(run({"--domain", "9"}, nullptr, &domain), 0);
  EXPECT_EQ(domain, 9) << "the flag wins over the environment";
  bool ran = false;
  for (const char* bad : {"seven", "300", "-1"}) {
    setenv("STREAK_DOMAIN_ID", bad, 1);
    EXPECT_EQ(run({}, &ran), 2) << bad;
  }
  EXPECT_FALSE(ran);
}

// The naming the body sees after apply_common_options, or the exit code's failure.
Result<Naming> naming_after(std::vector<std::string> args) {
  Naming naming = Naming::kPlain;
  const int code = run_with(std::move(args), [&](CommonOptions& options) -> Status {
    if (auto applied = apply_common_options(options); !applied) return applied;
    naming = options.dds.naming;
    return ok_status();
  });
  if (code != 0) return make_error(ErrorCode::kConfig, "exit code {}", code);
  return naming;
}

TEST_F(ServiceMainTest, NamingIsPlainByDefaultAndRos2FromTheFlagOrTheEnvironment) {
  EXPECT_EQ(*naming_after({}), Naming::kPlain);
  EXPECT_EQ(*naming_after({"--naming", "ros2"}), Naming::kRos2);
  EXPECT_FALSE(naming_after({"--naming", "ros"}).ok());
  setenv("STREAK_NAMING", "ros2", 1);
  EXPECT_EQ(*naming_after({}), Naming::kRos2);
  EXPECT_EQ(*naming_after({"--naming", "plain"}), Naming::kPlain) << "the flag wins";
  setenv("STREAK_NAMING", "dds", 1);
  EXPECT_FALSE(naming_after({}).ok()) << "a bad STREAK_NAMING is a configuration error";
}

}  // namespace
}  // namespace streak::dds
