// SPDX-License-Identifier: Apache-2.0
// DDS Security in tests: a security folder made at test time by the project's own script
// (deploy/security/make-certs.sh, with the streak-security built alongside; the test target
// defines STREAK_MAKE_CERTS and STREAK_SECURITY_TOOL), and loopback participants with an
// identity of it.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <fmt/format.h>

#include "dds_test_support.hpp"

namespace streak::testing {

// Runs make-certs.sh [options] DIR [identities]; on failure the error carries its output.
inline Status make_certs(const std::filesystem::path& dir, const std::string& options = "",
                         const std::string& identities = "") {
  std::filesystem::create_directories(dir);
  const std::filesystem::path log = dir / "make-certs.log";
  const std::string command =
      fmt::format("bash '{}' --tool '{}' {} '{}' {} >> '{}' 2>&1", STREAK_MAKE_CERTS,
                  STREAK_SECURITY_TOOL, options, dir.string(), identities, log.string());
  if (std::system(command.c_str()) == 0) return ok_status();
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  return make_error(ErrorCode::kIo, "{} failed:\n{}", command, text.str());
}

// A participant over 127.0.0.1 with `identity` of the security folder `dir`.
inline Result<std::unique_ptr<dds::ServiceContext>> secured_context(
    int domain_id, const std::filesystem::path& dir, const std::string& identity) {
  dds::DdsConfig config;
  config.domain_id = domain_id;
  config.transport = dds::Transport::kLoopback;
  config.participant_name = "test-" + identity;
  config.security = {dir.string(), identity};
  return dds::ServiceContext::create(config);
}

// A loopback participant: unsecured when `security` is empty, else with `identity` of it.
inline std::unique_ptr<dds::ServiceContext> participant(int domain_id,
                                                        const std::filesystem::path& security,
                                                        const std::string& identity) {
  if (security.empty()) return loopback_context(domain_id, identity.c_str());
  auto ctx = secured_context(domain_id, security, identity);
  EXPECT_TRUE(ctx.ok()) << (ctx.ok() ? "" : ctx.error().message);
  return ctx.ok() ? std::move(*ctx) : nullptr;
}

}  // namespace streak::testing
