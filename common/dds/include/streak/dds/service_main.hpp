// SPDX-License-Identifier: Apache-2.0
// What every service executable shares: the DDS/logging command-line options, the stop flag set
// by SIGINT/SIGTERM, and a main wrapper that turns errors into a log line and an exit code.
#pragma once

#include <atomic>
#include <functional>
#include <string>

#include <CLI/CLI.hpp>

#include "streak/cli/run_main.hpp"
#include "streak/core/result.hpp"
#include "streak/dds/await_readers.hpp"
#include "streak/dds/context.hpp"
#include "streak/dds/peer_watchdog.hpp"

namespace streak::dds {

struct CommonOptions {
  DdsConfig dds;
  std::string transport = "default";  // default | loopback | shm | udp
  std::string naming = "plain";       // plain | ros2, into dds.naming
  std::string peers;                  // comma-separated host[:port], into dds.peers
  std::string log_level = "info";     // trace, debug, info, warn, error
  // With DDS Security: a peer that announces an identity and stays unauthenticated this long
  // stops the service, so that its supervisor starts a participant that authenticates afresh
  // (PeerWatchdog); 0: never.
  double peer_timeout_s = 30.0;
};

// Adds --domain, --transport, --naming, --peers, --discovery-server, --profile,
// --participant-profile, --security, --identity, --peer-timeout, --log-level. Defaults come from
// STREAK_DOMAIN_ID, STREAK_TRANSPORT, STREAK_NAMING, STREAK_PEERS, STREAK_DISCOVERY_SERVER,
// STREAK_SECURITY, STREAK_IDENTITY, STREAK_PEER_TIMEOUT and STREAK_LOG_LEVEL when set
// (docker-compose passes them). The identity defaults to `identity`, or
// to the service name when that is empty.
void add_common_options(CLI::App& app, CommonOptions& options, const std::string& service_name,
                        const std::string& identity = "");

// Adds --wait-FLAG_NAME (what: why to wait) and --wait-timeout for a service's ReaderWait.
void add_reader_wait_options(CLI::App& app, ReaderWait& wait, const std::string& flag_name,
                             const std::string& what);

// Validates the options after parsing and applies the log level.
Status apply_common_options(CommonOptions& options);

// Adds --naming (plain or ros2, default STREAK_NAMING or plain) to a tool without a participant
// that writes names (streak-security's permissions), with the same help as the services'.
void add_naming_option(CLI::App& app, std::string& naming);

// Installs SIGINT/SIGTERM handlers (once) and returns the flag they set.
const std::atomic<bool>& stop_requested();

// The main wrapper of every executable (exit codes 0 ok, 1 failure, 2 usage).
using cli::run_main;

// The body every service's main shares (the "component main" of ROS 2): apply the common options,
// create the participant, construct the service with its config, run it until SIGINT/SIGTERM, or
// until the PeerWatchdog gives up on a peer (then an error: the supervisor starts it afresh).
template <class Service, class Config>
Status run_service(CommonOptions& common, const Config& config) {
  if (auto applied = apply_common_options(common); !applied) return applied;
  auto ctx = ServiceContext::create(common.dds);
  if (!ctx) return ctx.error();
  PeerWatchdog watchdog(
      **ctx, std::chrono::milliseconds(static_cast<std::int64_t>(common.peer_timeout_s * 1000)),
      stop_requested());
  auto service = Service::create(**ctx, config);
  if (!service) return service.error();
  Status ran = (*service)->run(watchdog.stop());
  if (auto cut = watchdog.failure()) return *cut;
  return ran;
}

}  // namespace streak::dds
