// SPDX-License-Identifier: Apache-2.0
// The five training-free baselines of the GTM paper with the exact semantics of the published
// implementation (algorithm.md section 5, golden/household0-baselines.json "semantics"): the
// priors are fitted once from a household's training samples, and every baseline's raw output
// goes through Baseline.step's post-processing (masked entries <- input edges, row / (row sum +
// 1e-8)). All arithmetic is float32 in the published order of operations, because argmax ties
// and near ties decide the evaluation counts. Shapes: N = vocabulary size; matrices N x N with
// rows = child, columns = parent.
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>

#include "streak/eval/detail/torch_float.hpp"
#include "streak/eval/predictor.hpp"
#include "streak/scene/time_grid.hpp"
#include "streak/scene/types.hpp"

namespace streak::eval {

// One FreMEn component: prior_T(t) = 2 amplitude cos(2 pi t / period - phase), entrywise.
struct SpectralComponent {
  double period_min = 0.0;    // T in minutes; +infinity gives the constant (mean) component
  Eigen::MatrixXf amplitude;  // N x N: sqrt(R^2 + I^2) / n_samples
  Eigen::MatrixXf phase;      // N x N: atan2(I, R)
};

// The published periods: infinity, one day, half a day.
inline constexpr double kFremenPeriodsMin[] = {std::numeric_limits<double>::infinity(), 1440.0,
                                               720.0};

// get_cooccurence_frequency: C = (1 + sum over the training samples of the *before* state's
// one-hot adjacency), each column divided by its sum, then everything by (n_samples + 1).
// Returns N x N. Every state must have size n_nodes.
Eigen::MatrixXf fit_cooccurrence(std::span<const scene::Day> train_days, std::int32_t n_nodes);

// get_spectral_components: from the training samples' *after* adjacency E_s and grid time t_s,
// R_T = sum E_s cos(2 pi t_s / T), I_T = sum E_s sin(2 pi t_s / T) (float32 accumulation in
// sample order), amplitude = sqrt(R^2 + I^2) / n_samples, phase = atan2(I, R).
std::vector<SpectralComponent> fit_spectral_components(std::span<const scene::Day> train_days,
                                                       std::int32_t n_nodes,
                                                       std::span<const double> periods_min);

// Base of the baselines: step() = run() then the published post-processing.
class Baseline : public RelocationPredictor {
 public:
  // dynamic_mask: N x N (algorithm.md section 1). lanes: width of torch's row sum to replay
  // (detail::kTorchLanesAvx512 by default, see detail/torch_float.hpp).
  explicit Baseline(Eigen::MatrixXf dynamic_mask, std::int32_t lanes = detail::kTorchLanesAvx512);

  // edges: N x N; returns N x N (see RelocationPredictor::step).
  Eigen::MatrixXf step(const Eigen::MatrixXf& edges, double time_min) final;

 protected:
  // The raw, unnormalised prediction (N x N) for input edges (N x N) at time_min. Only the
  // entries where the mask is 1 are used.
  virtual Eigen::MatrixXf run(const Eigen::MatrixXf& edges, double time_min) = 0;
  const Eigen::MatrixXf& dynamic_mask() const { return dynamic_mask_; }
  std::int32_t n_nodes() const { return static_cast<std::int32_t>(dynamic_mask_.rows()); }

 private:
  Eigen::MatrixXf dynamic_mask_;
  std::int32_t lanes_;
};

// LastSeen: the input edges (nothing moves).
class LastSeen final : public Baseline {
 public:
  using Baseline::Baseline;
  std::string name() const override { return "LastSeen"; }

 protected:
  Eigen::MatrixXf run(const Eigen::MatrixXf& edges, double time_min) override;
};

// StaticSemantic: the co-occurrence prior C (N x N), whatever the input.
class StaticSemantic final : public Baseline {
 public:
  StaticSemantic(Eigen::MatrixXf dynamic_mask, Eigen::MatrixXf cooccurrence,
                 std::int32_t lanes = detail::kTorchLanesAvx512);
  std::string name() const override { return "StaticSemantic"; }

 protected:
  Eigen::MatrixXf run(const Eigen::MatrixXf& edges, double time_min) override;

 private:
  Eigen::MatrixXf cooccurrence_;
};

// LastSeenAndStaticSemantic: C * (E (1 - p) + p / N) entrywise, p = prob_change = 0.4.
class LastSeenAndStaticSemantic final : public Baseline {
 public:
  LastSeenAndStaticSemantic(Eigen::MatrixXf dynamic_mask, Eigen::MatrixXf cooccurrence,
                            double prob_change = 0.4,
                            std::int32_t lanes = detail::kTorchLanesAvx512);
  std::string name() const override { return "LastSeenAndStaticSemantic"; }

 protected:
  Eigen::MatrixXf run(const Eigen::MatrixXf& edges, double time_min) override;

 private:
  Eigen::MatrixXf cooccurrence_;
  float keep_;     // float32(1 - p)
  float uniform_;  // float32(p / N)
};

// FreMEn prior at time t (N x N): sum over components of 2 A_T cos(2 pi t / T - P_T), in float32
// as the published code computes it. Cached per time (a rollout revisits each grid time).
class FremenPrior {
 public:
  FremenPrior(std::vector<SpectralComponent> components, Eigen::MatrixXf dynamic_mask);
  // N x N; entries where the mask is 0 are left 0 (the post-processing replaces them anyway).
  const Eigen::MatrixXf& at(double time_min);

 private:
  std::vector<SpectralComponent> components_;
  Eigen::MatrixXf dynamic_mask_;
  std::unordered_map<double, Eigen::MatrixXf> cache_;
};

// Fremen: the FreMEn prior at the step's time, whatever the input.
class Fremen final : public Baseline {
 public:
  Fremen(Eigen::MatrixXf dynamic_mask, std::vector<SpectralComponent> components,
         std::int32_t lanes = detail::kTorchLanesAvx512);
  std::string name() const override { return "Fremen"; }

 protected:
  Eigen::MatrixXf run(const Eigen::MatrixXf& edges, double time_min) override;

 private:
  FremenPrior prior_;
};

// FremenStateConditioned: prior + (E - prior) exp(-dt / time_decay), dt = 10, time_decay = 25.
class FremenStateConditioned final : public Baseline {
 public:
  FremenStateConditioned(Eigen::MatrixXf dynamic_mask, std::vector<SpectralComponent> components,
                         double dt_min = scene::kDefaultDtMin, double time_decay_min = 25.0,
                         std::int32_t lanes = detail::kTorchLanesAvx512);
  std::string name() const override { return "FremenStateConditioned"; }

 protected:
  Eigen::MatrixXf run(const Eigen::MatrixXf& edges, double time_min) override;

 private:
  FremenPrior prior_;
  float decay_;  // float32(exp(-dt / time_decay))
};

// The five baselines in the published order (LastSeen, StaticSemantic,
// LastSeenAndStaticSemantic, Fremen, FremenStateConditioned), fitted from train_days.
// dynamic_mask: N x N, the size of every state in train_days.
std::vector<std::unique_ptr<Baseline>> make_baselines(
    std::span<const scene::Day> train_days, const Eigen::MatrixXf& dynamic_mask,
    double dt_min = scene::kDefaultDtMin, std::int32_t lanes = detail::kTorchLanesAvx512);

}  // namespace streak::eval
