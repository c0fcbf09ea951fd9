// SPDX-License-Identifier: Apache-2.0
// Consolidation (elastic weight consolidation, paper eq. 5; algorithm.md section 4): a quadratic
// penalty that holds the parameters the previous sessions found important near their values at
// the end of the previous session,
//
//   L_consolidation = (lambda / 2) sum_i F_i (theta_i - anchor_i)^2,
//   dL/dtheta_i     = lambda F_i (theta_i - anchor_i).
//
// The 1/2 is the paper's: lambda multiplies the gradient exactly, so lambda = 200 (the paper's
// best) means the gradient 200 F (theta - anchor). F is the diagonal empirical Fisher at the
// anchor theta^{k-1}: the mean over the session's training samples of the squared per-sample
// gradient of L_model (batch size 1, so per-sample and per-batch gradients agree). By default F is
// replaced after every session (the paper's equation); online EWC (F <- gamma F_old + F_new) is an
// option. Every vector here has n_params entries (ParamLayout::n_params()).
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

#include <Eigen/Core>

#include "streak/core/result.hpp"
#include "streak/learn/session_sample.hpp"
#include "streak/model/gtm.hpp"

namespace streak::learn {

enum class FisherMode : std::uint8_t {
  kReplace = 0,  // F = F_new after each session (paper)
  kOnline = 1,   // F = gamma F_old + F_new (online EWC); the first session gives F = F_new
};

const char* fisher_mode_name(FisherMode mode);  // "replace", "online"
Result<FisherMode> parse_fisher_mode(std::string_view text);

struct ConsolidationConfig {
  double lambda = 200.0;  // weight of the penalty (paper's best of 80, 100, 200)
  FisherMode fisher_mode = FisherMode::kReplace;
  double gamma = 0.9;  // online decay of the old Fisher, in [0, 1]
};

// kConfig unless lambda >= 0 and finite, 0 <= gamma <= 1.
Status validate_consolidation_config(const ConsolidationConfig& config);

// Diagonal empirical Fisher at model's current parameters: (1/n) sum_s g_s^2, g_s the gradient
// of L_model on sample s alone (Gtm::loss_and_gradient). Squares are summed in double in sample
// order and rounded to float once. Returns n_params; samples must not be empty. Uses (and
// overwrites the last forward pass of) model; the parameters are unchanged.
Eigen::VectorXf compute_fisher(model::Gtm<float>& model, std::span<const SessionSample> samples);

class Consolidation {
 public:
  explicit Consolidation(ConsolidationConfig config = {});

  const ConsolidationConfig& config() const { return config_; }
  // True once consolidate() (or restore()) gave it a Fisher and an anchor.
  bool active() const { return anchor_.size() > 0; }
  const Eigen::VectorXf& fisher() const { return fisher_; }  // n_params (empty if inactive)
  const Eigen::VectorXf& anchor() const { return anchor_; }  // n_params (empty if inactive)

  // End of a session: anchor = params (theta^k), F = fisher_new (replace) or
  // gamma F + fisher_new (online, when a previous F exists). Both n_params.
  void consolidate(const Eigen::VectorXf& fisher_new, const Eigen::VectorXf& params);
  // Sets F and the anchor as saved (a checkpoint); both n_params.
  void restore(Eigen::VectorXf fisher, Eigen::VectorXf anchor);

  // (lambda / 2) sum F_i (params_i - anchor_i)^2, accumulated in double; 0 if inactive.
  double penalty(const Eigen::VectorXf& params) const;
  // grad += lambda F (params - anchor) in float (nothing if inactive). Both n_params. This is the
  // GtmTrainer::ExtraGradient of the STREAK loss.
  void add_gradient(const Eigen::VectorXf& params, Eigen::VectorXf& grad) const;

 private:
  ConsolidationConfig config_;
  Eigen::VectorXf fisher_;  // n_params
  Eigen::VectorXf anchor_;  // n_params
};

}  // namespace streak::learn
