// SPDX-License-Identifier: Apache-2.0
// Fitting the baselines' priors from a household's training samples, exactly as the published
// reader.py helpers do it (get_cooccurence_frequency, get_spectral_components): float32
// tensors throughout, sample order = day order then time order, the per-sample cos/sin taken in
// double (numpy on a Python float) and rounded to float32 when multiplied into the float32
// edges.
#include <cmath>
#include <numbers>

#include "streak/core/check.hpp"
#include "streak/eval/baselines.hpp"

namespace streak::eval {
namespace {

void check_state(const scene::ParentVector& state, std::int32_t n_nodes) {
  STREAK_CHECK(static_cast<std::int32_t>(state.size()) == n_nodes,
               "a training state does not have the vocabulary's size N");
}

}  // namespace

Eigen::MatrixXf fit_cooccurrence(std::span<const scene::Day> train_days, std::int32_t n_nodes) {
  STREAK_CHECK(n_nodes > 0, "fit_cooccurrence: N must be positive");
  // all_edges = ones_like(prev_edges) + sum of prev_edges (integer counts, exact in float32).
  Eigen::MatrixXf all_edges = Eigen::MatrixXf::Ones(n_nodes, n_nodes);
  std::int64_t n_samples = 0;
  for (const scene::Day& day : train_days) {
    for (const scene::Sample& sample : day.samples) {
      check_state(sample.before, n_nodes);
      for (std::int32_t i = 0; i < n_nodes; ++i) {
        const scene::NodeIndex parent = sample.before[static_cast<std::size_t>(i)];
        if (parent != scene::kNoParent) all_edges(i, parent) += 1.0f;
      }
      ++n_samples;
    }
  }
  // prior = all_edges / all_edges.sum(dim=0) / (n + 1): column sums are exact integers.
  const Eigen::RowVectorXf column_sums = all_edges.colwise().sum();
  const float denominator = static_cast<float>(n_samples + 1);
  Eigen::MatrixXf prior(n_nodes, n_nodes);
  for (std::int32_t j = 0; j < n_nodes; ++j) {
    for (std::int32_t i = 0; i < n_nodes; ++i) {
      const float by_column = all_edges(i, j) / column_sums(j);
      prior(i, j) = by_column / denominator;
    }
  }
  return prior;
}

std::vector<SpectralComponent> fit_spectral_components(std::span<const scene::Day> train_days,
                                                       std::int32_t n_nodes,
                                                       std::span<const double> periods_min) {
  STREAK_CHECK(n_nodes > 0, "fit_spectral_components: N must be positive");
  const std::size_t n_periods = periods_min.size();
  std::vector<Eigen::MatrixXf> reals(n_periods, Eigen::MatrixXf::Zero(n_nodes, n_nodes));
  std::vector<Eigen::MatrixXf> imags(n_periods, Eigen::MatrixXf::Zero(n_nodes, n_nodes));
  std::int64_t n_samples = 0;
  for (const scene::Day& day : train_days) {
    for (const scene::Sample& sample : day.samples) {
      check_state(sample.after, n_nodes);
      for (std::size_t h = 0; h < n_periods; ++h) {
        // 2*np.pi*time/period with a Python int time: double, left to right.
        const double angle = 2.0 * std::numbers::pi * sample.time_min / periods_min[h];
        // edges * np.cos(...): the scalar is rounded to float32 for the float32 product.
        const auto c = static_cast<float>(std::cos(angle));
        const auto s = static_cast<float>(std::sin(angle));
        for (std::int32_t i = 0; i < n_nodes; ++i) {
          const scene::NodeIndex parent = sample.after[static_cast<std::size_t>(i)];
          if (parent == scene::kNoParent) continue;  // adding 0 * c changes nothing
          reals[h](i, parent) += c;
          imags[h](i, parent) += s;
        }
      }
      ++n_samples;
    }
  }
  STREAK_CHECK(n_samples > 0, "fit_spectral_components: no training samples");
  const auto n_float = static_cast<float>(n_samples);
  std::vector<SpectralComponent> components;
  components.reserve(n_periods);
  for (std::size_t h = 0; h < n_periods; ++h) {
    SpectralComponent component;
    component.period_min = periods_min[h];
    component.amplitude.resize(n_nodes, n_nodes);
    component.phase.resize(n_nodes, n_nodes);
    for (std::int32_t j = 0; j < n_nodes; ++j) {
      for (std::int32_t i = 0; i < n_nodes; ++i) {
        const float r = reals[h](i, j);
        const float im = imags[h](i, j);
        // np.sqrt(np.square(r) + np.square(i)) / n, every step rounded to float32.
        const float r2 = r * r;
        const float i2 = im * im;
        const float magnitude = std::sqrt(r2 + i2);
        component.amplitude(i, j) = magnitude / n_float;
        // np.arctan2 on float32 arrays, taken as the correctly rounded float32 value.
        component.phase(i, j) =
            static_cast<float>(std::atan2(static_cast<double>(im), static_cast<double>(r)));
      }
    }
    components.push_back(std::move(component));
  }
  return components;
}

}  // namespace streak::eval
