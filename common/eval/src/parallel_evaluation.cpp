// SPDX-License-Identifier: Apache-2.0
// The rollout evaluation on several threads (see parallel_evaluation.hpp).
#include "streak/eval/parallel_evaluation.hpp"

#include <algorithm>
#include <future>
#include <vector>

#include "streak/core/check.hpp"

namespace streak::eval {

void add_counts(const EvaluationResult& part, EvaluationResult& total) {
  STREAK_CHECK(part.by_lookahead.size() == total.by_lookahead.size() &&
                   part.by_change_type.size() == total.by_change_type.size() &&
                   part.by_ratio.size() == total.by_ratio.size() &&
                   part.n_evaluated_nodes == total.n_evaluated_nodes,
               "add_counts: evaluations of different shapes");
  total.n_days += part.n_days;
  total.n_samples += part.n_samples;
  for (std::size_t k = 0; k < part.by_lookahead.size(); ++k) {
    total.by_lookahead[k] += part.by_lookahead[k];
  }
  for (std::size_t k = 0; k < part.by_change_type.size(); ++k) {
    for (std::size_t t = 0; t < kNumChangeTypes; ++t) {
      total.by_change_type[k][t] += part.by_change_type[k][t];
    }
  }
  for (std::size_t r = 0; r < part.by_ratio.size(); ++r) {
    for (std::size_t k = 0; k < part.by_ratio[r].by_lookahead.size(); ++k) {
      total.by_ratio[r].by_lookahead[k] += part.by_ratio[r].by_lookahead[k];
    }
  }
}

EvaluationResult evaluate_in_parallel(const PredictorFactory& make_predictor,
                                      std::span<const scene::Day> test_days,
                                      const Eigen::MatrixXf& dynamic_mask,
                                      std::span<const scene::NodeIndex> home_locations,
                                      const EvaluationOptions& options, std::int32_t n_threads) {
  STREAK_CHECK(n_threads >= 1, "evaluate_in_parallel: n_threads must be >= 1");
  const std::size_t n_blocks =
      std::max<std::size_t>(1, std::min(static_cast<std::size_t>(n_threads), test_days.size()));
  const auto evaluate_block = [&](std::size_t b) {
    const std::size_t begin = test_days.size() * b / n_blocks;
    const std::size_t end = test_days.size() * (b + 1) / n_blocks;
    const std::unique_ptr<RelocationPredictor> predictor = make_predictor();
    return evaluate(*predictor, test_days.subspan(begin, end - begin), dynamic_mask, home_locations,
                    options);
  };
  std::vector<std::future<EvaluationResult>> others;
  for (std::size_t b = 1; b < n_blocks; ++b) {
    others.push_back(std::async(std::launch::async, evaluate_block, b));
  }
  EvaluationResult result = evaluate_block(0);
  for (std::future<EvaluationResult>& block : others) add_counts(block.get(), result);
  return result;
}

EvaluationResult evaluate_household_in_parallel(const PredictorFactory& make_predictor,
                                                const scene::Household& household,
                                                std::int32_t household_index,
                                                const Eigen::MatrixXf& dynamic_mask,
                                                const EvaluationOptions& options,
                                                std::int32_t n_threads) {
  EvaluationResult result = evaluate_in_parallel(make_predictor, household.test, dynamic_mask,
                                                 household.home, options, n_threads);
  result.household = household_index;
  return result;
}

}  // namespace streak::eval
