// SPDX-License-Identifier: Apache-2.0
// The main wrapper and --log-level (see run_main.hpp).
#include "streak/cli/run_main.hpp"

#include <exception>

#include <spdlog/spdlog.h>

namespace streak::cli {

void add_log_level_option(CLI::App& app, std::string& level, const std::string& debug_note) {
  app.add_option("--log-level", level,
                 "trace, debug" + debug_note + ", info, warn, error (env STREAK_LOG_LEVEL)")
      ->capture_default_str()
      ->envname("STREAK_LOG_LEVEL");
}

Status apply_log_level(const std::string& level) {
  const auto parsed = spdlog::level::from_str(level);
  if (parsed == spdlog::level::off && level != "off") {
    return make_error(ErrorCode::kConfig, "unknown log level '{}'", level);
  }
  spdlog::set_level(parsed);
  return ok_status();
}

int run_main(CLI::App& app, int argc, char** argv, const std::function<Status()>& body) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);             // prints the help, or the error and a hint
    return code == 0 ? kExitOk : kExitUsage;  // CLI11's own codes are 105-114
  }
  spdlog::set_pattern(fmt::format("[%H:%M:%S.%e] [{}] [%^%l%$] %v", app.get_name()));
  try {
    const Status status = body();
    if (!status) {
      spdlog::error("{}", status.error().message);
      return status.error().code == ErrorCode::kConfig ? kExitUsage : kExitFailure;
    }
    return kExitOk;
  } catch (const std::exception& e) {
    spdlog::critical("unexpected exception: {}", e.what());
    return kExitFailure;
  }
}

}  // namespace streak::cli
