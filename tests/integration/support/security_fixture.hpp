// SPDX-License-Identifier: Apache-2.0
// DDS Security in tests: a security folder made at test time by the project's own script
// (deploy/security/make-certs.sh, with the streak-security built alongside; the test target
// defines STREAK_MAKE_CERTS and STREAK_SECURITY_TOOL), and loopback participants with an
// identity of it.
#pragma once

#include <cstdio>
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

// Runs `command` in the shell; what it printed (stdout and stderr), or an error carrying it.
inline Result<std::string> command_output(const std::string& command) {
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return make_error(ErrorCode::kIo, "cannot run {}", command);
  std::string output;
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) {
    output.append(buffer, n);
  }
  if (pclose(pipe) != 0) return make_error(ErrorCode::kIo, "{} failed:\n{}", command, output);
  return output;
}

// Runs make-certs.sh ARGUMENTS (already quoted for the shell); its output.
inline Result<std::string> run_make_certs(const std::string& arguments) {
  return command_output(
      fmt::format("bash '{}' --tool '{}' {}", STREAK_MAKE_CERTS, STREAK_SECURITY_TOOL, arguments));
}

// make-certs.sh --revoke NAME DIR: revokes that identity and rewrites DIR/ca/crl.pem.
inline Result<std::string> revoke(const std::filesystem::path& dir, const std::string& name) {
  return run_make_certs(fmt::format("--revoke '{}' '{}'", name, dir.string()));
}

// Signs `xml` into `p7s` with the CA of the security folder `dir`, as make-certs.sh does.
inline Status sign_with_ca(const std::filesystem::path& dir, const std::filesystem::path& xml,
                           const std::filesystem::path& p7s) {
  auto output = command_output(fmt::format(
      "openssl smime -sign -text -in '{}' -out '{}' -signer '{}/ca/ca.pem' -inkey '{}/ca/ca.key'",
      xml.string(), p7s.string(), dir.string(), dir.string()));
  if (!output) return output.error();
  return ok_status();
}

inline std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

inline void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::trunc) << text;
}

// The permission bits of `path`, e.g. 0600.
inline unsigned mode_of(const std::filesystem::path& path) {
  return static_cast<unsigned>(std::filesystem::status(path).permissions()) & 0777u;
}

// A certificate's lifetime in whole days (notAfter - notBefore, from openssl x509), or -1.
inline long lifetime_days(const std::filesystem::path& certificate) {
  auto days = command_output(
      fmt::format("end=$(openssl x509 -in '{0}' -noout -enddate | cut -d= -f2) && "
                  "start=$(openssl x509 -in '{0}' -noout -startdate | cut -d= -f2) && "
                  "echo $(( ($(date -u -d \"$end\" +%s) - $(date -u -d \"$start\" +%s)) / 86400 ))",
                  certificate.string()));
  return days ? std::stol(*days) : -1;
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
