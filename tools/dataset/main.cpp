// SPDX-License-Identifier: Apache-2.0
// streak-dataset: `stats`, `validate` and `synth` over STREAK datasets (HOMER compact or raw form,
// or the synthetic households).
#include <map>

#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "streak/cli/run_main.hpp"

int main(int argc, char** argv) {
  using streak::scene::DatasetForm;
  CLI::App app{"streak-dataset: statistics, validation and synthetic STREAK datasets"};
  app.require_subcommand(1);
  const std::map<std::string, DatasetForm> forms{
      {"auto", DatasetForm::kAuto}, {"compact", DatasetForm::kCompact}, {"raw", DatasetForm::kRaw}};

  std::string log_level = "info";
  streak::cli::add_log_level_option(app, log_level);
  std::string dir;
  DatasetForm form = DatasetForm::kAuto;
  bool json = false;
  auto* stats = app.add_subcommand("stats", "per-household node, day, sample and move counts");
  stats->add_option("--data", dir, "dataset directory")->required();
  stats->add_option("--form", form, "compact, raw or auto (compact if both exist)")
      ->transform(CLI::CheckedTransformer(forms, CLI::ignore_case));
  stats->add_flag("--json", json, "print JSON");

  auto* validate = app.add_subcommand("validate", "load everything, print OK or the first error");
  validate->add_option("--data", dir, "dataset directory")->required();
  validate->add_option("--form", form, "compact, raw or auto")
      ->transform(CLI::CheckedTransformer(forms, CLI::ignore_case));

  streak::scene::SyntheticConfig config;
  auto* synth = app.add_subcommand("synth", "write synthetic households in the compact form");
  synth->add_option("--out", dir, "output directory")->required();
  synth->add_option("--households", config.n_households, "number of households")
      ->capture_default_str();
  synth->add_option("--train-days", config.n_train_days, "training days per household")
      ->capture_default_str();
  synth->add_option("--test-days", config.n_test_days, "test days per household")
      ->capture_default_str();
  synth->add_option("--seed", config.seed, "random seed")->capture_default_str();

  return streak::cli::run_main(app, argc, argv, [&]() -> streak::Status {
    if (auto applied = streak::cli::apply_log_level(log_level); !applied) return applied;
    if (stats->parsed()) return streak::tools::run_stats(dir, form, json);
    if (validate->parsed()) return streak::tools::run_validate(dir, form);
    return streak::tools::run_synth(dir, config);
  });
}
