// SPDX-License-Identifier: Apache-2.0
// The rollout evaluation of algorithm.md section 5, as the published evaluation code computes it
// (golden/household0-baselines.json "semantics"). For every test day and grid step s the
// predictor is rolled forward over samples s .. min(s + L - 1, last sample of the day): step 0
// sees sample s's before-state one-hot, step i > 0 its own previous output, at sample (s+i)'s
// time. Per evaluated node, the predicted first change is the first step at which the decision
// rule (first_move.hpp) predicts another location than the node's at s; the true first
// change is the first step whose after-state differs from it. At lookahead k a node counts as
// moved (prediction / truth) if that first change is at a step <= k, giving the five outcomes.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "streak/eval/first_move.hpp"
#include "streak/eval/predictor.hpp"
#include "streak/scene/dataset.hpp"
#include "streak/scene/time_grid.hpp"
#include "streak/scene/types.hpp"

namespace streak::eval {

struct EvaluationOptions {
  std::int32_t n_lookahead = scene::kMaxLookahead;  // L: rollout steps
  DecisionRule rule;  // the paper's argmax rule by default (first_move.hpp)
  // Also score these move ratios (with rule.threshold) on the same rollouts: the trade-off
  // between moves found and false moves, for choosing the rule on validation days.
  std::vector<double> sweep_ratios;
};

// Raw counts of one (lookahead, breakdown) cell, over evaluated nodes and test steps.
struct OutcomeCounts {
  std::int64_t n_moved_correct = 0;    // both moved, same destination      ("correct")
  std::int64_t n_moved_wrong = 0;      // both moved, different destination ("wrong")
  std::int64_t n_moved_missed = 0;     // truth moved, prediction did not   ("missed")
  std::int64_t n_unmoved_wrong = 0;    // prediction moved, truth did not   ("fp")
  std::int64_t n_unmoved_correct = 0;  // neither moved                     ("tn")

  std::int64_t n_moved() const { return n_moved_correct + n_moved_wrong + n_moved_missed; }
  std::int64_t n_unmoved() const { return n_unmoved_wrong + n_unmoved_correct; }
  std::int64_t n_total() const { return n_moved() + n_unmoved(); }
  // Percentages: moved outcomes over n_moved(), unmoved ones over n_unmoved(); 0 if empty.
  double moved_correct_percent() const { return percent(n_moved_correct, n_moved()); }
  double moved_wrong_percent() const { return percent(n_moved_wrong, n_moved()); }
  double moved_missed_percent() const { return percent(n_moved_missed, n_moved()); }
  double unmoved_correct_percent() const { return percent(n_unmoved_correct, n_unmoved()); }
  double unmoved_wrong_percent() const { return percent(n_unmoved_wrong, n_unmoved()); }

  OutcomeCounts& operator+=(const OutcomeCounts& o);
  friend bool operator==(const OutcomeCounts&, const OutcomeCounts&) = default;

 private:
  static double percent(std::int64_t part, std::int64_t whole) {
    return whole == 0 ? 0.0 : 100.0 * static_cast<double>(part) / static_cast<double>(whole);
  }
};

// The evaluated nodes: the rows of the dynamic mask (N x N) with a nonzero entry, ascending.
std::vector<scene::NodeIndex> evaluated_rows(const Eigen::MatrixXf& dynamic_mask);

// The first changes of one evaluated node within one rollout of n_lookahead steps (a step of
// n_lookahead means none): the prediction's and the truth's, each the first step whose location
// differs from the node's location at the rollout's start, and where it goes.
struct FirstChanges {
  std::int32_t predicted_step = 0;
  scene::NodeIndex predicted_location = -1;
  std::int32_t true_step = 0;
  scene::NodeIndex true_location = -1;
  scene::ChangeType true_change = scene::ChangeType::kNone;  // of the true first change
};

// The node's outcome at lookahead k: one of the five counts is 1. A change "moved" the node by
// lookahead k if its step is <= k.
OutcomeCounts outcome_at(const FirstChanges& changes, std::int32_t lookahead);

// Breakdown index = scene::ChangeType of the true first change (kNone for nodes the truth does
// not move by that lookahead, which hold all the unmoved outcomes).
inline constexpr std::size_t kNumChangeTypes = 4;
using ChangeTypeCounts = std::array<OutcomeCounts, kNumChangeTypes>;

// The evaluation of one predictor on one household's test days.
struct EvaluationResult {
  std::string predictor;        // RelocationPredictor::name()
  std::int32_t household = -1;  // set by the caller; -1 = unnamed
  EvaluationOptions options;
  std::int64_t n_days = 0;
  std::int64_t n_samples = 0;  // test steps s
  std::int64_t n_evaluated_nodes = 0;
  std::vector<OutcomeCounts> by_lookahead;       // size L; each sums to n_samples x n_nodes
  std::vector<ChangeTypeCounts> by_change_type;  // size L if home locations were given, else 0
  // One per options.sweep_ratios, in its order: that move ratio's counts, size L each.
  struct RatioCounts {
    double move_ratio = 1.0;
    std::vector<OutcomeCounts> by_lookahead;
  };
  std::vector<RatioCounts> by_ratio;
};

// Evaluates `predictor` on `test_days` (states of size N). dynamic_mask: N x N; the evaluated
// nodes are its rows with a nonzero entry. home_locations: size N (each node's parent in the
// first graph of the training data, scene::home_locations) for the change-type breakdown
// (scene::change_types of the sample holding the true first change), or empty to skip it.
// The predictor must return N x N from every step (checked).
EvaluationResult evaluate(RelocationPredictor& predictor, std::span<const scene::Day> test_days,
                          const Eigen::MatrixXf& dynamic_mask,
                          std::span<const scene::NodeIndex> home_locations,
                          const EvaluationOptions& options = {});

// evaluate() on one household of a dataset: its test days, its home locations for the
// breakdown; result.household = household_index (the protocol evaluates households 0..k after
// session k, each separately).
EvaluationResult evaluate_household(RelocationPredictor& predictor,
                                    const scene::Household& household, std::int32_t household_index,
                                    const Eigen::MatrixXf& dynamic_mask,
                                    const EvaluationOptions& options = {});

}  // namespace streak::eval
