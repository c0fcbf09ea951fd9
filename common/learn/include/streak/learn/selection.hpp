// SPDX-License-Identifier: Apache-2.0
// Which samples of a session the memory buffer keeps (the "most informative" of paper eq. 6-7),
// given the session's candidates, their features f(s) under the current model (curation.hpp) and
// a quota. Every rule returns the kept candidates in rank order (rank 0 first); all are
// deterministic (kRandom draws from a generator seeded by the caller).
//
//   kMeanFeature (the paper's reading, default): nearest to the candidates' mean f(s), Euclidean
//     on the raw 54 values. Measured on HOMER household0, the 14 raw time values hold ~100 % of
//     the spread, so this keeps ~11 grid times of the day: a time-of-day filter.
//   kStandardisedMeanFeature: the same on f(s) with every dimension scaled to unit standard
//     deviation over the candidates (constant dimensions dropped), so node, edge and time parts
//     weigh by their information, not their units.
//   kClassMean (ER-GNN's Mean Feature selection, Zhou et al. 2021): one class per sample, the
//     quota shared by the classes in proportion to their sizes (largest remainder), and within a
//     class the samples nearest its own mean standardised feature. The class of a sample is
//     "no move" or (the first node, by index, whose parent changes, its new parent).
//   kStratified: the same allocation over strata (hour of the day of the target time t,
//     0..23) x (some node moves or none), nearest the stratum's mean standardised feature first:
//     the kept set covers the day.
//   kRandom: a uniform random subset (shuffle_in_place, training_order.hpp), the control.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "streak/core/result.hpp"
#include "streak/scene/types.hpp"

namespace streak::learn {

enum class SelectionRule : std::uint8_t {
  kMeanFeature = 0,
  kStandardisedMeanFeature = 1,
  kClassMean = 2,
  kStratified = 3,
  kRandom = 4,
};

// "mean-feature", "standardised-mean-feature", "class-mean", "stratified", "random".
const char* selection_rule_name(SelectionRule rule);
Result<SelectionRule> parse_selection_rule(std::string_view text);

// Columns of features (F x n, any F >= 1) ordered by Euclidean distance to their mean,
// ascending; equal distances keep column order. Returns a permutation of 0..n-1.
std::vector<std::int32_t> rank_by_centroid(const Eigen::MatrixXf& features);

// features (F x n) with every row scaled to zero mean and unit standard deviation over the n
// columns (population sd, in double); rows with sd 0 are dropped.
Eigen::MatrixXd standardise_rows(const Eigen::MatrixXf& features);

// Group sizes -> how many of each group a quota of `quota` keeps: proportional, floors first,
// the remaining ones to the largest fractional parts (ties: lower group index). Never more than
// a group holds; the sum is min(quota, sum of sizes).
std::vector<std::int64_t> allocate_quota(std::span<const std::int64_t> group_sizes,
                                         std::int64_t quota);

struct SelectionInput {
  const Eigen::MatrixXf* features = nullptr;        // kFeatureLength x n: f(s) under theta^k
  std::span<const scene::Sample* const> samples{};  // the n candidates, in stream order
  std::int64_t quota = 0;                           // how many to keep (clamped to [0, n])
  std::uint64_t seed = 0;                           // kRandom only
};

// The kept candidates (indices into samples) in rank order: min(quota, n) of them.
std::vector<std::int32_t> select_samples(SelectionRule rule, const SelectionInput& input);

}  // namespace streak::learn
