// SPDX-License-Identifier: Apache-2.0
// streak-train's command line, in the service's library so that a test parses the launcher's argv
// with it: every TrainServiceConfig field, the preset and its learning flags, and the DDS options
// every service takes.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "streak/dds/service_main.hpp"
#include "streak/learn/strategy_options.hpp"
#include "train_service.hpp"

namespace streak::services {

struct TrainCommandLine {
  dds::CommonOptions common;
  TrainServiceConfig config;
  std::string strategy = "streak";
  learn::StrategyOverrides overrides;
};

// Adds every option to app, writing into line (which must outlive the parse).
void add_train_options(CLI::App& app, TrainCommandLine& line);
// The service's config after the parse; kConfig when the options do not make one.
Result<TrainServiceConfig> train_config(const TrainCommandLine& line);

}  // namespace streak::services
