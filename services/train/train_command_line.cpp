// SPDX-License-Identifier: Apache-2.0
// streak-train's options (see train_command_line.hpp).
#include "train_command_line.hpp"

namespace streak::services {

void add_train_options(CLI::App& app, TrainCommandLine& line) {
  TrainServiceConfig& config = line.config;
  dds::add_common_options(app, line.common, "train");
  app.add_option("--data", config.data_dir, "dataset directory (vocabulary)")->required();
  app.add_option("--checkpoints", config.checkpoint_dir, "checkpoint directory")
      ->capture_default_str();
  app.add_option("--strategy", line.strategy, "preset: " + learn::strategy_presets_help())
      ->capture_default_str();
  app.add_option("--epochs", config.training.n_epochs, "epochs per session")->capture_default_str();
  app.add_option("--seed", config.training.seed, "initialisation / shuffle / selection seed")
      ->capture_default_str();
  learn::add_strategy_options(app, line.overrides);  // unset: the preset's value
}

Result<TrainServiceConfig> train_config(const TrainCommandLine& line) {
  TrainServiceConfig config = line.config;
  auto configured = learn::configure_strategy(line.strategy, line.overrides);
  if (!configured) return configured.error();
  config.training = *configured;  // the learner's part: the buffer service curates
  config.training.n_epochs = line.config.training.n_epochs;
  config.training.seed = line.config.training.seed;
  return config;
}

}  // namespace streak::services
