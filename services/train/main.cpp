// SPDX-License-Identifier: Apache-2.0
// streak-train: session-by-session GTM training with the consolidation loss.
#include "train_command_line.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Trains the GTM one learning session at a time and publishes model snapshots.",
               "streak-train"};
  streak::services::TrainCommandLine line;
  streak::services::add_train_options(app, line);
  return streak::dds::run_main(app, argc, argv, [&]() -> streak::Status {
    auto config = streak::services::train_config(line);
    if (!config) return config.error();
    return streak::dds::run_service<streak::services::TrainService>(line.common, *config);
  });
}
