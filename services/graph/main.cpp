// SPDX-License-Identifier: Apache-2.0
// streak-graph: observations -> graph states, deltas and training samples per dt tick.
#include "graph_command_line.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Builds graph states, deltas and samples on the dt grid.", "streak-graph"};
  streak::services::GraphCommandLine line;
  streak::services::add_graph_options(app, line);
  return streak::dds::run_main(app, argc, argv, [&]() -> streak::Status {
    auto config = streak::services::graph_config(line);
    if (!config) return config.error();
    return streak::dds::run_service<streak::services::GraphService>(line.common, *config);
  });
}
