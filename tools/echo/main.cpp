// SPDX-License-Identifier: Apache-2.0
// streak-echo: any pipeline topic as JSON lines on stdout (logs go to stderr), or --list.
#include <iostream>

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "echo.hpp"
#include "streak/dds/service_main.hpp"

int main(int argc, char** argv) {
  spdlog::set_default_logger(spdlog::stderr_color_mt("streak-echo"));
  CLI::App app{"Prints every sample of a pipeline topic as one JSON line.", "streak-echo"};
  streak::dds::CommonOptions common;
  streak::echo::EchoOptions options;
  bool list = false;
  streak::dds::add_common_options(app, common, "echo");
  app.add_option("topic", options.topic, "topic name, e.g. streak/predict/relocations");
  app.add_option("--count", options.count, "exit after N samples (0: no limit)")
      ->capture_default_str();
  app.add_option("--timeout", options.timeout_s, "exit after SECONDS (0: until SIGINT)")
      ->capture_default_str();
  app.add_flag("--list", list, "name every topic, its type and QoS profile, and exit");
  return streak::dds::run_main(app, argc, argv, [&]() -> streak::Status {
    if (list) {
      streak::echo::list_topics(std::cout);
      return streak::ok_status();
    }
    if (options.topic.empty()) return streak::make_error(streak::ErrorCode::kConfig, "no TOPIC");
    if (auto applied = streak::dds::apply_common_options(common); !applied) return applied;
    auto ctx = streak::dds::ServiceContext::create(common.dds);
    if (!ctx) return ctx.error();
    auto n = streak::echo::run_echo(**ctx, options, std::cout, streak::dds::stop_requested());
    if (!n) return n.error();
    spdlog::info("{} samples from {}", *n, options.topic);
    return streak::ok_status();
  });
}
