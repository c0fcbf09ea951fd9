// SPDX-License-Identifier: Apache-2.0
// streak-buffer's command line, in the service's library so that a test parses the launcher's
// argv with it: every BufferServiceConfig field, the trainer's preset and learning flags (the
// buffer ones are used), and the DDS options every service takes.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "buffer_service.hpp"
#include "streak/dds/service_main.hpp"
#include "streak/learn/strategy_options.hpp"

namespace streak::services {

struct BufferCommandLine {
  dds::CommonOptions common;
  BufferServiceConfig config;
  std::string strategy = "streak";
  learn::StrategyOverrides overrides;
  bool inspect_only = false;
};

// Adds every option to app, writing into line (which must outlive the parse).
void add_buffer_options(CLI::App& app, BufferCommandLine& line);
// The service's config after the parse (the preset and overrides resolved); kConfig when the
// options do not make one.
Result<BufferServiceConfig> buffer_config(const BufferCommandLine& line);

}  // namespace streak::services
