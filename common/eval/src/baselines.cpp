// SPDX-License-Identifier: Apache-2.0
// The five baselines (published baselines/baselines.py) on top of Baseline.step's
// post-processing. Every formula keeps the published float32 operation order; the comments
// quote the Python expression each line reproduces.
#include "streak/eval/baselines.hpp"

#include <cmath>
#include <numbers>
#include <utility>

#include "streak/core/check.hpp"

namespace streak::eval {
namespace {

void check_square(const Eigen::MatrixXf& m, Eigen::Index n, const char* what) {
  STREAK_CHECK(m.rows() == n && m.cols() == n, what);
}

}  // namespace

Baseline::Baseline(Eigen::MatrixXf dynamic_mask, std::int32_t lanes)
    : dynamic_mask_(std::move(dynamic_mask)), lanes_(lanes) {
  STREAK_CHECK(dynamic_mask_.rows() == dynamic_mask_.cols() && dynamic_mask_.rows() > 0,
               "Baseline: the dynamic mask must be N x N");
}

Eigen::MatrixXf Baseline::step(const Eigen::MatrixXf& edges, double time_min) {
  check_square(edges, dynamic_mask_.rows(), "Baseline::step: edges must be N x N");
  Eigen::MatrixXf result = run(edges, time_min);
  check_square(result, dynamic_mask_.rows(), "Baseline::run must return N x N");
  detail::replace_masked_and_normalize(result, edges, dynamic_mask_, lanes_);
  return result;
}

Eigen::MatrixXf LastSeen::run(const Eigen::MatrixXf& edges, double /*time_min*/) { return edges; }

StaticSemantic::StaticSemantic(Eigen::MatrixXf dynamic_mask, Eigen::MatrixXf cooccurrence,
                               std::int32_t lanes)
    : Baseline(std::move(dynamic_mask), lanes), cooccurrence_(std::move(cooccurrence)) {
  check_square(cooccurrence_, n_nodes(), "StaticSemantic: the prior must be N x N");
}

Eigen::MatrixXf StaticSemantic::run(const Eigen::MatrixXf& /*edges*/, double /*time_min*/) {
  return cooccurrence_;
}

LastSeenAndStaticSemantic::LastSeenAndStaticSemantic(Eigen::MatrixXf dynamic_mask,
                                                     Eigen::MatrixXf cooccurrence,
                                                     double prob_change, std::int32_t lanes)
    : Baseline(std::move(dynamic_mask), lanes),
      cooccurrence_(std::move(cooccurrence)),
      // (1 - prob_change) and prob_change / N are Python floats, rounded to float32 when they
      // meet the float32 tensor.
      keep_(static_cast<float>(1.0 - prob_change)),
      uniform_(static_cast<float>(prob_change / static_cast<double>(n_nodes()))) {
  check_square(cooccurrence_, n_nodes(), "LastSeenAndStaticSemantic: the prior must be N x N");
}

Eigen::MatrixXf LastSeenAndStaticSemantic::run(const Eigen::MatrixXf& edges, double /*time_min*/) {
  // next_edges = edges * (1 - p); next_edges += p / N; return cooc * next_edges
  Eigen::ArrayXXf next_edges = edges.array() * keep_;
  next_edges += uniform_;
  return (cooccurrence_.array() * next_edges).matrix();
}

FremenPrior::FremenPrior(std::vector<SpectralComponent> components, Eigen::MatrixXf dynamic_mask)
    : components_(std::move(components)), dynamic_mask_(std::move(dynamic_mask)) {
  for (const SpectralComponent& c : components_) {
    check_square(c.amplitude, dynamic_mask_.rows(), "FremenPrior: amplitude must be N x N");
    check_square(c.phase, dynamic_mask_.rows(), "FremenPrior: phase must be N x N");
  }
}

const Eigen::MatrixXf& FremenPrior::at(double time_min) {
  if (auto it = cache_.find(time_min); it != cache_.end()) return it->second;
  const Eigen::Index n = dynamic_mask_.rows();
  // batch['time'] is a float32 tensor; 2*np.pi*time is float32(2 pi) * time in float32, then
  // / period (float32; 0 for the infinite period), then - phase, then np.cos in float32.
  const auto time = static_cast<float>(time_min);
  const float two_pi_time = static_cast<float>(2.0 * std::numbers::pi) * time;
  Eigen::MatrixXf prior = Eigen::MatrixXf::Zero(n, n);
  std::vector<float> angle_base(components_.size());
  for (std::size_t h = 0; h < components_.size(); ++h) {
    angle_base[h] = two_pi_time / static_cast<float>(components_[h].period_min);
  }
  for (Eigen::Index j = 0; j < n; ++j) {
    for (Eigen::Index i = 0; i < n; ++i) {
      if (dynamic_mask_(i, j) == 0.0f) continue;  // replaced by the input edges afterwards
      // sum([...]) starts from 0 and adds the components in period order.
      float sum = 0.0f;
      for (std::size_t h = 0; h < components_.size(); ++h) {
        const SpectralComponent& c = components_[h];
        const float angle = angle_base[h] - c.phase(i, j);
        const auto cosine = static_cast<float>(std::cos(static_cast<double>(angle)));
        const float twice_amplitude = 2.0f * c.amplitude(i, j);
        sum += twice_amplitude * cosine;
      }
      prior(i, j) = sum;
    }
  }
  return cache_.emplace(time_min, std::move(prior)).first->second;
}

Fremen::Fremen(Eigen::MatrixXf dynamic_mask, std::vector<SpectralComponent> components,
               std::int32_t lanes)
    : Baseline(dynamic_mask, lanes), prior_(std::move(components), std::move(dynamic_mask)) {}

Eigen::MatrixXf Fremen::run(const Eigen::MatrixXf& /*edges*/, double time_min) {
  return prior_.at(time_min);
}

FremenStateConditioned::FremenStateConditioned(Eigen::MatrixXf dynamic_mask,
                                               std::vector<SpectralComponent> components,
                                               double dt_min, double time_decay_min,
                                               std::int32_t lanes)
    : Baseline(dynamic_mask, lanes),
      prior_(std::move(components), std::move(dynamic_mask)),
      // np.exp(-dt / time_decay) is a float64 scalar, rounded to float32 against the tensor.
      decay_(static_cast<float>(std::exp(-dt_min / time_decay_min))) {}

Eigen::MatrixXf FremenStateConditioned::run(const Eigen::MatrixXf& edges, double time_min) {
  // posterior = prior + (edges - prior) * decay_exponent
  const Eigen::MatrixXf& prior = prior_.at(time_min);
  Eigen::ArrayXXf difference = edges.array() - prior.array();
  difference *= decay_;
  return (prior.array() + difference).matrix();
}

std::vector<std::unique_ptr<Baseline>> make_baselines(std::span<const scene::Day> train_days,
                                                      const Eigen::MatrixXf& dynamic_mask,
                                                      double dt_min, std::int32_t lanes) {
  const auto n = static_cast<std::int32_t>(dynamic_mask.rows());
  Eigen::MatrixXf cooccurrence = fit_cooccurrence(train_days, n);
  std::vector<SpectralComponent> spectral =
      fit_spectral_components(train_days, n, kFremenPeriodsMin);
  std::vector<std::unique_ptr<Baseline>> baselines;
  baselines.push_back(std::make_unique<LastSeen>(dynamic_mask, lanes));
  baselines.push_back(std::make_unique<StaticSemantic>(dynamic_mask, cooccurrence, lanes));
  baselines.push_back(
      std::make_unique<LastSeenAndStaticSemantic>(dynamic_mask, cooccurrence, 0.4, lanes));
  baselines.push_back(std::make_unique<Fremen>(dynamic_mask, spectral, lanes));
  baselines.push_back(std::make_unique<FremenStateConditioned>(dynamic_mask, std::move(spectral),
                                                               dt_min, 25.0, lanes));
  return baselines;
}

}  // namespace streak::eval
