// SPDX-License-Identifier: Apache-2.0
// streak-ingest: streams a dataset (or relays live observations) onto the pipeline's topics.
#include "ingest_command_line.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Validates observations and publishes them with session/day events.",
               "streak-ingest"};
  streak::services::IngestCommandLine line;
  streak::services::add_ingest_options(app, line);
  return streak::dds::run_main(app, argc, argv, [&]() -> streak::Status {
    auto config = streak::services::ingest_config(line);
    if (!config) return config.error();
    return streak::dds::run_service<streak::services::IngestService>(line.common, *config);
  });
}
