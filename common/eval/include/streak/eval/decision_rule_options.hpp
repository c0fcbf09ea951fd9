// SPDX-License-Identifier: Apache-2.0
// The decision rule's command-line options, one definition for the predictor service and the
// experiment runner (header-only: only executables that already parse with CLI11 include it).
#pragma once

#include <CLI/CLI.hpp>

#include "streak/eval/first_move.hpp"

namespace streak::eval {

// Adds --move-ratio and --threshold (DecisionRule) to app.
inline void add_decision_rule_options(CLI::App& app, DecisionRule& rule) {
  app.add_option("--move-ratio", rule.move_ratio,
                 "a node moves when its most probable other parent has at least this times the "
                 "probability of its current one (1: the paper's argmax rule; < 1: more moves)")
      ->capture_default_str();
  app.add_option("--threshold", rule.threshold,
                 "a move counts only if its probability exceeds this")
      ->capture_default_str();
}

}  // namespace streak::eval
