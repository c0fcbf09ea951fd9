// SPDX-License-Identifier: Apache-2.0
// What every service executable shares: the DDS/logging command-line options, the stop flag set
// by SIGINT/SIGTERM, and a main wrapper that turns errors into a log line and an exit code.
#pragma once

#include <atomic>
#include <functional>
#include <string>

#include <CLI/CLI.hpp>

#include "streak/core/result.hpp"
#include "streak/dds/context.hpp"

namespace streak::dds {

struct CommonOptions {
  DdsConfig dds;
  std::string transport = "default";  // default | loopback | shm
  std::string log_level = "info";     // trace, debug, info, warn, error
};

// Adds --domain, --transport, --profile, --participant-profile, --log-level. Defaults come from
// STREAK_DOMAIN_ID and STREAK_TRANSPORT when set (docker-compose passes them).
void add_common_options(CLI::App& app, CommonOptions& options, const std::string& service_name);

// Validates the options after parsing and applies the log level.
Status apply_common_options(CommonOptions& options);

// Installs SIGINT/SIGTERM handlers (once) and returns the flag they set.
const std::atomic<bool>& stop_requested();

// Parses argv into `app`, runs `body`, logs a failure and returns the process exit code
// (0 ok, 1 runtime error, 2 usage error). Exceptions are caught here and only here.
int run_main(CLI::App& app, int argc, char** argv, const std::function<Status()>& body);

}  // namespace streak::dds
