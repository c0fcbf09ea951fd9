// SPDX-License-Identifier: Apache-2.0
// The rollout evaluation on several threads. Test days are independent rollouts and the result
// is integer counts, so splitting the days into contiguous blocks, one predictor per block, and
// adding the blocks' counts gives exactly evaluate()'s result for any number of threads.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <span>

#include <Eigen/Core>

#include "streak/eval/evaluation.hpp"

namespace streak::eval {

// A predictor of its own for one thread (a model copy: predictors keep per-call state).
using PredictorFactory = std::function<std::unique_ptr<RelocationPredictor>()>;

// Adds part's counts (days, samples, every cell) to total; both must come from the same
// predictor, mask and options.
void add_counts(const EvaluationResult& part, EvaluationResult& total);

// evaluate() with the days in min(n_threads, days) contiguous blocks, each rolled by a predictor
// from make_predictor on a thread of its own (the caller's for the first). n_threads >= 1.
EvaluationResult evaluate_in_parallel(const PredictorFactory& make_predictor,
                                      std::span<const scene::Day> test_days,
                                      const Eigen::MatrixXf& dynamic_mask,
                                      std::span<const scene::NodeIndex> home_locations,
                                      const EvaluationOptions& options, std::int32_t n_threads);

// evaluate_household() on several threads.
EvaluationResult evaluate_household_in_parallel(const PredictorFactory& make_predictor,
                                                const scene::Household& household,
                                                std::int32_t household_index,
                                                const Eigen::MatrixXf& dynamic_mask,
                                                const EvaluationOptions& options,
                                                std::int32_t n_threads);

}  // namespace streak::eval
