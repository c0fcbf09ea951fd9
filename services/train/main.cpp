// SPDX-License-Identifier: Apache-2.0
// streak-train: session-by-session GTM training with the consolidation loss.
#include "streak/dds/service_main.hpp"
#include "train_service.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Trains the GTM one learning session at a time and publishes model snapshots.",
               "streak-train"};
  streak::dds::CommonOptions common;
  streak::services::TrainServiceConfig config;
  std::string strategy = "streak";
  std::string fisher = "replace";
  streak::dds::add_common_options(app, common, "train");
  app.add_option("--data", config.data_dir, "dataset directory (vocabulary)")->required();
  app.add_option("--checkpoints", config.checkpoint_dir, "checkpoint directory")
      ->capture_default_str();
  app.add_option("--strategy", strategy, "streak, finetuned or joint")->capture_default_str();
  app.add_option("--epochs", config.strategy.n_epochs, "epochs per session")->capture_default_str();
  app.add_option("--seed", config.strategy.seed, "initialisation / shuffle seed")
      ->capture_default_str();
  app.add_option("--lambda", config.strategy.consolidation.lambda, "consolidation weight")
      ->capture_default_str();
  app.add_option("--fisher", fisher, "replace (paper) or online")->capture_default_str();
  app.add_option("--gamma", config.strategy.consolidation.gamma, "online Fisher decay")
      ->capture_default_str();
  app.add_option("--lr", config.strategy.adam.learning_rate, "Adam learning rate")
      ->capture_default_str();
  return streak::dds::run_main(app, argc, argv, [&]() -> streak::Status {
    auto parsed_strategy = streak::learn::parse_strategy(strategy);
    if (!parsed_strategy) return parsed_strategy.error();
    config.strategy.strategy = *parsed_strategy;
    auto parsed_fisher = streak::learn::parse_fisher_mode(fisher);
    if (!parsed_fisher) return parsed_fisher.error();
    config.strategy.consolidation.fisher_mode = *parsed_fisher;
    return streak::dds::run_service<streak::services::TrainService>(common, config);
  });
}
