// SPDX-License-Identifier: Apache-2.0
// streak-train: session-by-session GTM training with the consolidation loss.
#include "streak/dds/service_main.hpp"
#include "streak/learn/strategy_options.hpp"
#include "train_service.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Trains the GTM one learning session at a time and publishes model snapshots.",
               "streak-train"};
  streak::dds::CommonOptions common;
  streak::services::TrainServiceConfig config;
  std::string strategy = "streak";
  streak::learn::StrategyOverrides overrides;
  streak::dds::add_common_options(app, common, "train");
  app.add_option("--data", config.data_dir, "dataset directory (vocabulary)")->required();
  app.add_option("--checkpoints", config.checkpoint_dir, "checkpoint directory")
      ->capture_default_str();
  app.add_option("--strategy", strategy, "preset: streak, streak-paper, finetuned or joint")
      ->capture_default_str();
  app.add_option("--epochs", config.training.n_epochs, "epochs per session")->capture_default_str();
  app.add_option("--seed", config.training.seed, "initialisation / shuffle / selection seed")
      ->capture_default_str();
  streak::learn::add_strategy_options(app, overrides);  // unset: the preset's value
  return streak::dds::run_main(app, argc, argv, [&]() -> streak::Status {
    const std::int32_t epochs = config.training.n_epochs;
    const std::uint64_t seed = config.training.seed;
    auto configured = streak::learn::configure_strategy(strategy, overrides);
    if (!configured) return configured.error();
    config.training = *configured;  // the learner's part: the buffer service curates
    config.training.n_epochs = epochs;
    config.training.seed = seed;
    return streak::dds::run_service<streak::services::TrainService>(common, config);
  });
}
