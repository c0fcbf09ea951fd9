// SPDX-License-Identifier: Apache-2.0
// The rollout evaluation (see evaluation.hpp). Per test step s it keeps, for each evaluated
// node, the first rollout step at which the prediction (first_move.hpp, the rule the predict
// service publishes) and the truth leave the node's location at s and where they go; the counts
// per lookahead follow from those four numbers.
#include "streak/eval/evaluation.hpp"

#include <algorithm>

#include "streak/core/check.hpp"
#include "streak/eval/first_move.hpp"
#include "streak/scene/delta.hpp"

namespace streak::eval {
namespace {

void check_state(const scene::ParentVector& state, Eigen::Index n) {
  STREAK_CHECK(static_cast<Eigen::Index>(state.size()) == n,
               "evaluate: a test state does not have the mask's size N");
}

// Adds the outcome of every node at every lookahead k to the result.
void add_outcomes(const std::vector<FirstChanges>& changes, bool with_breakdown,
                  EvaluationResult& result) {
  const auto n_lookahead = static_cast<std::int32_t>(result.by_lookahead.size());
  for (const FirstChanges& c : changes) {
    for (std::int32_t k = 0; k < n_lookahead; ++k) {
      const OutcomeCounts delta = outcome_at(c, k);
      const auto kk = static_cast<std::size_t>(k);
      result.by_lookahead[kk] += delta;
      if (with_breakdown) {
        const auto type = c.true_step <= k ? c.true_change : scene::ChangeType::kNone;
        result.by_change_type[kk][static_cast<std::size_t>(type)] += delta;
      }
    }
  }
}

// The outcomes of `changes` with the predicted first changes of `scorer` instead.
void add_swept_outcomes(const FirstMoveScorer& scorer, const std::vector<FirstChanges>& changes,
                        std::vector<OutcomeCounts>& by_lookahead) {
  const auto n_lookahead = static_cast<std::int32_t>(by_lookahead.size());
  for (std::size_t e = 0; e < changes.size(); ++e) {
    FirstChanges c = changes[e];
    c.predicted_step = n_lookahead;
    c.predicted_location = -1;
    if (const std::optional<FirstMove>& move = scorer.move(e)) {
      c.predicted_step = move->step;
      c.predicted_location = move->location;
    }
    for (std::int32_t k = 0; k < n_lookahead; ++k) {
      by_lookahead[static_cast<std::size_t>(k)] += outcome_at(c, k);
    }
  }
}

}  // namespace

std::vector<scene::NodeIndex> evaluated_rows(const Eigen::MatrixXf& dynamic_mask) {
  std::vector<scene::NodeIndex> rows;
  for (Eigen::Index i = 0; i < dynamic_mask.rows(); ++i) {
    if ((dynamic_mask.row(i).array() != 0.0f).any())
      rows.push_back(static_cast<scene::NodeIndex>(i));
  }
  return rows;
}

OutcomeCounts outcome_at(const FirstChanges& c, std::int32_t lookahead) {
  const bool predicted = c.predicted_step <= lookahead;
  const bool truth = c.true_step <= lookahead;
  OutcomeCounts outcome;
  if (predicted && truth) {
    (c.predicted_location == c.true_location ? outcome.n_moved_correct : outcome.n_moved_wrong) = 1;
  } else if (truth) {
    outcome.n_moved_missed = 1;
  } else if (predicted) {
    outcome.n_unmoved_wrong = 1;
  } else {
    outcome.n_unmoved_correct = 1;
  }
  return outcome;
}

OutcomeCounts& OutcomeCounts::operator+=(const OutcomeCounts& o) {
  n_moved_correct += o.n_moved_correct;
  n_moved_wrong += o.n_moved_wrong;
  n_moved_missed += o.n_moved_missed;
  n_unmoved_wrong += o.n_unmoved_wrong;
  n_unmoved_correct += o.n_unmoved_correct;
  return *this;
}

EvaluationResult evaluate(RelocationPredictor& predictor, std::span<const scene::Day> test_days,
                          const Eigen::MatrixXf& dynamic_mask,
                          std::span<const scene::NodeIndex> home_locations,
                          const EvaluationOptions& options) {
  const Eigen::Index n = dynamic_mask.rows();
  STREAK_CHECK(n > 0 && dynamic_mask.cols() == n, "evaluate: the dynamic mask must be N x N");
  STREAK_CHECK(options.n_lookahead > 0, "evaluate: n_lookahead must be positive");
  const bool with_breakdown = !home_locations.empty();
  STREAK_CHECK(!with_breakdown || static_cast<Eigen::Index>(home_locations.size()) == n,
               "evaluate: home_locations must be empty or of size N");

  const std::vector<scene::NodeIndex> evaluated = evaluated_rows(dynamic_mask);
  FirstMoveScorer predicted(evaluated, options.rule);
  const std::span<const scene::NodeIndex> rows = predicted.rows();
  const std::int32_t n_lookahead = options.n_lookahead;
  std::vector<FirstMoveScorer> swept;  // one per options.sweep_ratios, on the same rollouts
  for (const double ratio : options.sweep_ratios) {
    swept.emplace_back(evaluated, DecisionRule{ratio, options.rule.threshold});
  }

  EvaluationResult result;
  result.predictor = predictor.name();
  result.options = options;
  result.n_evaluated_nodes = static_cast<std::int64_t>(rows.size());
  result.by_lookahead.assign(static_cast<std::size_t>(n_lookahead), OutcomeCounts{});
  if (with_breakdown) result.by_change_type.assign(static_cast<std::size_t>(n_lookahead), {});
  for (const double ratio : options.sweep_ratios) {
    result.by_ratio.push_back({ratio, std::vector<OutcomeCounts>(
                                          static_cast<std::size_t>(n_lookahead), OutcomeCounts{})});
  }

  std::vector<FirstChanges> changes(rows.size());
  std::vector<std::vector<scene::ChangeType>> day_change_types;  // per sample of the day, size N
  const scene::ParentVector home(home_locations.begin(), home_locations.end());
  for (const scene::Day& day : test_days) {
    ++result.n_days;
    const auto n_samples = static_cast<std::int32_t>(day.samples.size());
    day_change_types.clear();
    if (with_breakdown) {
      for (const scene::Sample& sample : day.samples) {
        check_state(sample.before, n);
        check_state(sample.after, n);
        day_change_types.push_back(scene::change_types(sample, home));
      }
    }
    for (std::int32_t s = 0; s < n_samples; ++s) {
      const scene::Sample& first = day.samples[static_cast<std::size_t>(s)];
      check_state(first.before, n);
      predicted.start(first.before);
      for (FirstMoveScorer& scorer : swept) scorer.start(first.before);
      for (FirstChanges& c : changes) {
        c = FirstChanges{n_lookahead, -1, n_lookahead, -1, scene::ChangeType::kNone};
      }
      // The window never crosses the end of the day.
      const std::int32_t n_steps = std::min(n_lookahead, n_samples - s);
      Eigen::MatrixXf edges = edges_from_parents(first.before);
      for (std::int32_t i = 0; i < n_steps; ++i) {
        const scene::Sample& sample = day.samples[static_cast<std::size_t>(s + i)];
        check_state(sample.after, n);
        Eigen::MatrixXf output = predictor.step(edges, sample.time_min);
        STREAK_CHECK(output.rows() == n && output.cols() == n,
                     "evaluate: the predictor must return N x N");
        predicted.score(output, i);
        for (FirstMoveScorer& scorer : swept) scorer.score(output, i);
        for (std::size_t e = 0; e < rows.size(); ++e) {
          const scene::NodeIndex row = rows[e];
          FirstChanges& c = changes[e];
          if (c.true_step == n_lookahead) {
            const scene::NodeIndex after = sample.after[static_cast<std::size_t>(row)];
            if (location_of(after) != predicted.start_location(e)) {
              c.true_step = i;
              c.true_location = location_of(after);
              if (with_breakdown) {
                c.true_change = day_change_types[static_cast<std::size_t>(s + i)]
                                                [static_cast<std::size_t>(row)];
              }
            }
          }
        }
        edges = std::move(output);  // the rollout feeds the float32 distribution back
      }
      for (std::size_t e = 0; e < rows.size(); ++e) {
        if (const std::optional<FirstMove>& move = predicted.move(e)) {
          changes[e].predicted_step = move->step;
          changes[e].predicted_location = move->location;
        }
      }
      add_outcomes(changes, with_breakdown, result);
      for (std::size_t r = 0; r < swept.size(); ++r) {
        add_swept_outcomes(swept[r], changes, result.by_ratio[r].by_lookahead);
      }
      ++result.n_samples;
    }
  }
  return result;
}

EvaluationResult evaluate_household(RelocationPredictor& predictor,
                                    const scene::Household& household, std::int32_t household_index,
                                    const Eigen::MatrixXf& dynamic_mask,
                                    const EvaluationOptions& options) {
  EvaluationResult result =
      evaluate(predictor, household.test, dynamic_mask, household.home, options);
  result.household = household_index;
  return result;
}

}  // namespace streak::eval
