// SPDX-License-Identifier: Apache-2.0
// The memory buffer's selection rules (see selection.hpp).
#include "streak/learn/selection.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <random>
#include <utility>

#include "streak/core/check.hpp"
#include "streak/core/enum_names.hpp"
#include "streak/learn/training_order.hpp"

namespace streak::learn {
namespace {

constexpr double kMinutesPerDay = 1440.0;

// Column order of f (F x n) by squared distance to the mean of its columns, ascending, ties by
// column. Distances in double, column by column in a fixed order: independent of vectorisation.
std::vector<std::int32_t> rank_columns(const Eigen::MatrixXd& f) {
  const Eigen::Index n = f.cols();
  std::vector<std::int32_t> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  if (n == 0) return order;
  const Eigen::VectorXd centroid = f.rowwise().sum() / static_cast<double>(n);
  std::vector<double> distance(static_cast<std::size_t>(n));
  for (Eigen::Index s = 0; s < n; ++s) {
    double d2 = 0.0;
    for (Eigen::Index r = 0; r < f.rows(); ++r) {
      const double diff = f(r, s) - centroid[r];
      d2 += diff * diff;
    }
    distance[static_cast<std::size_t>(s)] = d2;
  }
  std::stable_sort(order.begin(), order.end(), [&](std::int32_t a, std::int32_t b) {
    return distance[static_cast<std::size_t>(a)] < distance[static_cast<std::size_t>(b)];
  });
  return order;
}

// Group of a sample for kClassMean: 0 = no move, else 1 + the first moving node's index * N +
// its new parent (+1 so kNoParent maps to 0).
std::int64_t move_class(const scene::Sample& sample) {
  const auto n = static_cast<std::int64_t>(sample.before.size());
  for (std::size_t i = 0; i < sample.before.size(); ++i) {
    if (sample.before[i] != sample.after[i]) {
      return 1 + static_cast<std::int64_t>(i) * (n + 1) + (sample.after[i] + 1);
    }
  }
  return 0;
}

// Group of a sample for kStratified: hour of the day of t, times 2, plus 1 if anything moves.
std::int64_t time_stratum(const scene::Sample& sample) {
  const double minute_of_day = std::fmod(std::max(sample.time_min, 0.0), kMinutesPerDay);
  const auto hour = static_cast<std::int64_t>(minute_of_day / 60.0);
  return 2 * hour + (sample.before != sample.after ? 1 : 0);
}

// Proportional allocation over groups, nearest each group's mean standardised feature first.
// The kept list is the groups in ascending key order, each in its own rank order.
std::vector<std::int32_t> select_by_groups(const SelectionInput& input,
                                           const std::vector<std::int64_t>& group_of) {
  std::map<std::int64_t, std::vector<std::int32_t>> members;  // key -> candidates, stream order
  for (std::size_t c = 0; c < group_of.size(); ++c) {
    members[group_of[c]].push_back(static_cast<std::int32_t>(c));
  }
  std::vector<std::int64_t> sizes;
  for (const auto& [key, list] : members) sizes.push_back(static_cast<std::int64_t>(list.size()));
  const std::vector<std::int64_t> keep = allocate_quota(sizes, input.quota);
  const Eigen::MatrixXd standardised = standardise_rows(*input.features);
  std::vector<std::int32_t> kept;
  std::size_t g = 0;
  for (const auto& [key, list] : members) {
    const std::int64_t n_keep = keep[g++];
    if (n_keep == 0) continue;
    Eigen::MatrixXd group(standardised.rows(), static_cast<Eigen::Index>(list.size()));
    for (std::size_t m = 0; m < list.size(); ++m) {
      group.col(static_cast<Eigen::Index>(m)) = standardised.col(list[m]);
    }
    const std::vector<std::int32_t> order = rank_columns(group);
    for (std::int64_t r = 0; r < n_keep; ++r) {
      kept.push_back(list[static_cast<std::size_t>(order[static_cast<std::size_t>(r)])]);
    }
  }
  return kept;
}

std::vector<std::int32_t> first(std::vector<std::int32_t> order, std::int64_t quota) {
  order.resize(static_cast<std::size_t>(
      std::clamp<std::int64_t>(quota, 0, static_cast<std::int64_t>(order.size()))));
  return order;
}

}  // namespace

const char* selection_rule_name(SelectionRule rule) {
  switch (rule) {
    case SelectionRule::kMeanFeature: return "mean-feature";
    case SelectionRule::kStandardisedMeanFeature: return "standardised-mean-feature";
    case SelectionRule::kClassMean: return "class-mean";
    case SelectionRule::kStratified: return "stratified";
    case SelectionRule::kRandom: return "random";
  }
  return "?";
}

Result<SelectionRule> parse_selection_rule(std::string_view text) {
  return parse_enum(
      text,
      std::array{SelectionRule::kMeanFeature, SelectionRule::kStandardisedMeanFeature,
                 SelectionRule::kClassMean, SelectionRule::kStratified, SelectionRule::kRandom},
      selection_rule_name, "selection rule");
}

std::vector<std::int32_t> rank_by_centroid(const Eigen::MatrixXf& features) {
  return rank_columns(features.cast<double>());
}

Eigen::MatrixXd standardise_rows(const Eigen::MatrixXf& features) {
  const Eigen::MatrixXd f = features.cast<double>();
  const Eigen::Index n = f.cols();
  std::vector<Eigen::Index> kept_rows;
  std::vector<std::pair<double, double>> moments;  // mean, sd
  for (Eigen::Index r = 0; r < f.rows(); ++r) {
    const double mean = n > 0 ? f.row(r).sum() / static_cast<double>(n) : 0.0;
    const double var =
        n > 0 ? (f.row(r).array() - mean).square().sum() / static_cast<double>(n) : 0.0;
    if (var > 0.0) {
      kept_rows.push_back(r);
      moments.emplace_back(mean, std::sqrt(var));
    }
  }
  Eigen::MatrixXd out(static_cast<Eigen::Index>(kept_rows.size()), n);
  for (std::size_t k = 0; k < kept_rows.size(); ++k) {
    const auto [mean, sd] = moments[k];
    out.row(static_cast<Eigen::Index>(k)) = (f.row(kept_rows[k]).array() - mean) / sd;
  }
  return out;
}

std::vector<std::int64_t> allocate_quota(std::span<const std::int64_t> group_sizes,
                                         std::int64_t quota) {
  const std::int64_t total =
      std::accumulate(group_sizes.begin(), group_sizes.end(), std::int64_t{0});
  std::vector<std::int64_t> keep(group_sizes.size(), 0);
  if (total == 0 || quota <= 0) return keep;
  if (quota >= total) return {group_sizes.begin(), group_sizes.end()};
  // Floors of quota * size / total (exact in integers), then the largest remainders.
  std::vector<std::pair<std::int64_t, std::size_t>> remainders;  // (remainder, group)
  std::int64_t assigned = 0;
  for (std::size_t g = 0; g < group_sizes.size(); ++g) {
    const std::int64_t scaled = quota * group_sizes[g];
    keep[g] = scaled / total;
    assigned += keep[g];
    remainders.emplace_back(scaled % total, g);
  }
  std::stable_sort(remainders.begin(), remainders.end(),
                   [](const auto& a, const auto& b) { return a.first > b.first; });
  for (std::size_t r = 0; assigned < quota && r < remainders.size(); ++r) {
    const std::size_t g = remainders[r].second;
    if (keep[g] < group_sizes[g]) {
      ++keep[g];
      ++assigned;
    }
  }
  return keep;
}

std::vector<std::int32_t> select_samples(SelectionRule rule, const SelectionInput& input) {
  STREAK_CHECK(input.features != nullptr &&
                   input.features->cols() == static_cast<Eigen::Index>(input.samples.size()),
               "select_samples: one feature column per candidate");
  const std::size_t n = input.samples.size();
  switch (rule) {
    case SelectionRule::kMeanFeature: return first(rank_by_centroid(*input.features), input.quota);
    case SelectionRule::kStandardisedMeanFeature:
      return first(rank_columns(standardise_rows(*input.features)), input.quota);
    case SelectionRule::kClassMean:
    case SelectionRule::kStratified: {
      std::vector<std::int64_t> group_of(n);
      for (std::size_t c = 0; c < n; ++c) {
        const scene::Sample& sample = *input.samples[c];
        group_of[c] = rule == SelectionRule::kClassMean ? move_class(sample) : time_stratum(sample);
      }
      return select_by_groups(input, group_of);
    }
    case SelectionRule::kRandom: {
      std::vector<std::int32_t> order(n);
      std::iota(order.begin(), order.end(), 0);
      std::mt19937_64 rng(input.seed);
      shuffle_in_place(order, rng);
      return first(std::move(order), input.quota);
    }
  }
  STREAK_CHECK(false, "select_samples: unknown rule");
  return {};
}

}  // namespace streak::learn
