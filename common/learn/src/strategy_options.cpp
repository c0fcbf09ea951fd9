// SPDX-License-Identifier: Apache-2.0
// The learning flags shared by every executable (see strategy_options.hpp).
#include "streak/learn/strategy_options.hpp"

#include <fmt/format.h>

namespace streak::learn {
namespace {

// An enum flag: text parsed by parse, shown by name.
template <class T, class Parse>
void add_enum_option(CLI::App& app, const std::string& flag, std::optional<T>& out, Parse parse,
                     const std::string& help) {
  app.add_option_function<std::string>(
      flag,
      [&out, parse, flag](const std::string& text) {
        auto value = parse(text);
        if (!value) throw CLI::ValidationError(flag, value.error().message);
        out = *value;
      },
      help);
}

template <class T>
void set_if(std::optional<T> value, T& field) {
  if (value) field = *value;
}

}  // namespace

void apply_overrides(const StrategyOverrides& o, StrategyConfig& config) {
  set_if(o.learning_rate, config.adam.learning_rate);
  set_if(o.reset_adam, config.reset_adam);
  set_if(o.lambda, config.consolidation.lambda);
  set_if(o.fisher_mode, config.consolidation.fisher_mode);
  set_if(o.gamma, config.consolidation.gamma);
  set_if(o.fisher_data, config.consolidation.fisher_data);
  set_if(o.fisher_scale, config.consolidation.fisher_scale);
  set_if(o.beta, config.buffer.beta);
  set_if(o.buffer_rule, config.buffer.rule);
  set_if(o.selection, config.buffer.selection);
  set_if(o.replay_placement, config.replay.placement);
  set_if(o.replay_weighting, config.replay.weighting);
  set_if(o.replay_distill, config.replay.distill);
  set_if(o.joint_shuffle, config.joint_shuffle);
}

Result<StrategyConfig> configure_strategy(const std::string& preset,
                                          const StrategyOverrides& overrides) {
  auto config = strategy_preset(preset);
  if (!config) return config.error();
  apply_overrides(overrides, *config);
  if (Status valid = validate_strategy_config(*config); !valid) return valid.error();
  return config;
}

void add_strategy_options(CLI::App& app, StrategyOverrides& o) {
  app.add_option("--lr", o.learning_rate, "Adam learning rate (1e-3)");
  app.add_option("--reset-adam", o.reset_adam,
                 "true: a fresh Adam every session (finetuned, streak; paper: false)");
  app.add_option("--lambda", o.lambda, "consolidation weight (paper: 200)");
  add_enum_option(app, "--fisher", o.fisher_mode, parse_fisher_mode,
                  "how F carries over: replace (paper), online (F = gamma F_old + F_new) or "
                  "per-session (one penalty per session)");
  app.add_option("--gamma", o.gamma, "online Fisher decay (0.9)");
  add_enum_option(app, "--fisher-data", o.fisher_data, parse_fisher_data,
                  "the Fisher's samples: training-set (D_k + M_{k-1}, paper) or new (D_k)");
  add_enum_option(app, "--fisher-scale", o.fisher_scale, parse_fisher_scale,
                  "each session's F: raw (paper) or mean-one (F / mean F, so lambda is "
                  "comparable across sessions)");
  app.add_option("--beta", o.beta, "buffer divisor (paper: 10)");
  add_enum_option(app, "--buffer-rule", o.buffer_rule, parse_buffer_rule,
                  "buffer quota: paper (eq. 7) or geometric (Table V's fit)");
  add_enum_option(app, "--selection", o.selection, parse_selection_rule,
                  "which samples the buffer keeps: mean-feature (paper), "
                  "standardised-mean-feature, class-mean, stratified or random");
  add_enum_option(app, "--replay-placement", o.replay_placement, parse_replay_placement,
                  "replay in the order: interleaved (paper), block (after D_k) or shuffled");
  add_enum_option(app, "--replay-weighting", o.replay_weighting, parse_replay_weighting,
                  "replay loss factor: none (paper), buffer (1/(beta(k-j+1))), balanced, or "
                  "frequency (the buffer weights as how often a sample is replayed)");
  app.add_option("--replay-distill", o.replay_distill,
                 "alpha: replay steps also match theta^{k-1}'s distributions (0: off, paper)");
  add_enum_option(app, "--joint-shuffle", o.joint_shuffle, parse_joint_shuffle,
                  "joint: reshuffle every epoch or once");
}

std::string exact_flag_value(double value) { return fmt::format("{}", value); }

std::vector<std::string> strategy_option_args(const StrategyOverrides& o) {
  std::vector<std::string> args;
  const auto add = [&args](const char* flag, const std::string& value) {
    args.emplace_back(flag);
    args.push_back(value);
  };
  if (o.learning_rate) add("--lr", exact_flag_value(*o.learning_rate));
  if (o.reset_adam) add("--reset-adam", *o.reset_adam ? "true" : "false");
  if (o.lambda) add("--lambda", exact_flag_value(*o.lambda));
  if (o.fisher_mode) add("--fisher", fisher_mode_name(*o.fisher_mode));
  if (o.gamma) add("--gamma", exact_flag_value(*o.gamma));
  if (o.fisher_data) add("--fisher-data", fisher_data_name(*o.fisher_data));
  if (o.fisher_scale) add("--fisher-scale", fisher_scale_name(*o.fisher_scale));
  if (o.beta) add("--beta", exact_flag_value(*o.beta));
  if (o.buffer_rule) add("--buffer-rule", buffer_rule_name(*o.buffer_rule));
  if (o.selection) add("--selection", selection_rule_name(*o.selection));
  if (o.replay_placement) add("--replay-placement", replay_placement_name(*o.replay_placement));
  if (o.replay_weighting) add("--replay-weighting", replay_weighting_name(*o.replay_weighting));
  if (o.replay_distill) add("--replay-distill", exact_flag_value(*o.replay_distill));
  if (o.joint_shuffle) add("--joint-shuffle", joint_shuffle_name(*o.joint_shuffle));
  return args;
}

}  // namespace streak::learn
