// SPDX-License-Identifier: Apache-2.0
// streak-graph's command line, in the service's library so that a test parses the launcher's argv
// with it: every GraphConfig field, and the DDS options every service takes.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "graph_service.hpp"
#include "streak/dds/service_main.hpp"

namespace streak::services {

struct GraphCommandLine {
  dds::CommonOptions common;
  GraphConfig config;
  std::string form = "auto";
};

// Adds every option to app, writing into line (which must outlive the parse).
void add_graph_options(CLI::App& app, GraphCommandLine& line);
// The service's config after the parse; kConfig when the options do not make one.
Result<GraphConfig> graph_config(const GraphCommandLine& line);

}  // namespace streak::services
