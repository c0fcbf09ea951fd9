// SPDX-License-Identifier: Apache-2.0
// The one place the learning settings meet a command line. Every executable that trains or
// curates (streak-experiment, streak-train, streak-buffer, streak-launch) takes the same flags
// through add_strategy_options, so a setting has one name, one parser and one default (the
// preset's). Flags that are not given leave the preset's value; the launcher hands the given ones
// on to its services with strategy_option_args, exactly (doubles in round-trip form).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "streak/core/result.hpp"
#include "streak/learn/strategy.hpp"

namespace streak::learn {

// Learning settings given on a command line; unset ones keep the preset's value.
// Epochs and seed are each executable's own flags (a run's, not a preset's).
struct StrategyOverrides {
  std::optional<double> learning_rate;
  std::optional<bool> reset_adam;
  std::optional<double> lambda;
  std::optional<FisherMode> fisher_mode;
  std::optional<double> gamma;
  std::optional<FisherData> fisher_data;
  std::optional<FisherScale> fisher_scale;
  std::optional<double> beta;
  std::optional<BufferRule> buffer_rule;
  std::optional<SelectionRule> selection;
  std::optional<ReplayPlacement> replay_placement;
  std::optional<ReplayWeighting> replay_weighting;
  std::optional<double> replay_distill;
  std::optional<JointShuffle> joint_shuffle;
};

// config with every set override applied.
void apply_overrides(const StrategyOverrides& overrides, StrategyConfig& config);
// The preset's config with the overrides applied; kConfig for an unknown preset or an invalid
// result (validate_strategy_config).
Result<StrategyConfig> configure_strategy(const std::string& preset,
                                          const StrategyOverrides& overrides);

// Registers --lr, --reset-adam, --lambda, --fisher, --gamma, --fisher-data, --fisher-scale,
// --beta, --buffer-rule, --selection, --replay-placement, --replay-weighting, --replay-distill,
// --joint-shuffle
// on app, writing into overrides (which must outlive the parse).
void add_strategy_options(CLI::App& app, StrategyOverrides& overrides);
// The flags that reproduce overrides (only the set ones), for a child process.
std::vector<std::string> strategy_option_args(const StrategyOverrides& overrides);
// A number as a child's flag value, exactly: its shortest round-trip form (1e-07, 200, 0.001).
std::string exact_flag_value(double value);

}  // namespace streak::learn
