// SPDX-License-Identifier: Apache-2.0
// The command-line convention every STREAK executable follows: run_main parses, runs the body and
// turns its Status into a log line and an exit code; --log-level sets spdlog's level.
//   exit 0: done (and --help);
//   exit 1: the work failed (a runtime error, an unexpected exception);
//   exit 2: a usage error (CLI11's parse errors, and ErrorCode::kConfig from the body: a bad
//           value CLI11 could not check, such as a --log-level or a preset name).
#pragma once

#include <functional>
#include <string>

#include <CLI/CLI.hpp>

#include "streak/core/result.hpp"

namespace streak::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitUsage = 2;

// Adds --log-level (trace, debug, info, warn, error, off; env STREAK_LOG_LEVEL) into level.
void add_log_level_option(CLI::App& app, std::string& level, const std::string& debug_note = "");
// Sets spdlog's level from the text; kConfig for an unknown level.
Status apply_log_level(const std::string& level);

// Parses argv into app, runs body, logs a failure and returns the exit code above. Exceptions
// are caught here and only here.
int run_main(CLI::App& app, int argc, char** argv, const std::function<Status()>& body);

}  // namespace streak::cli
