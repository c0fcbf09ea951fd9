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
// gradient of L_model (batch size 1, so per-sample and per-batch gradients agree), over the
// session's whole training set (D_k + M_{k-1}, default) or over D_k alone (Avalanche's EWC: the
// task's own data). How F and the anchor carry over from session to session (FisherMode):
//   kReplace (paper's equation, default): F = F_k, anchor = theta^k.
//   kOnline (online EWC, Schwarz et al. 2018): F = gamma F + F_k, anchor = theta^k.
//   kPerSession (Kirkpatrick et al. 2017: one penalty per past session, sum_j (lambda / 2)
//     F_j (theta - theta^j)^2): kept as its exact equivalent F = sum_j F_j with the anchor the
//     F-weighted mean sum_j F_j theta^j / F (theta^k where F = 0). The gradient is the sum's
//     exactly; the penalty's value differs from the sum's by a constant (dropped).
// FisherScale::kMeanOne divides each session's F_k by its mean over the parameters before it is
// folded in, so lambda means the same for every session and model size (the raw F of a session
// that is already fitted is tiny, and lambda 200 then means little); kRaw (paper) keeps F_k.
// Every vector here has n_params entries (ParamLayout::n_params()).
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
  kReplace = 0,     // F = F_new after each session (paper)
  kOnline = 1,      // F = gamma F_old + F_new (online EWC); the first session gives F = F_new
  kPerSession = 2,  // one penalty per past session (as F sum and F-weighted anchor)
};

const char* fisher_mode_name(FisherMode mode);  // "replace", "online", "per-session"
Result<FisherMode> parse_fisher_mode(std::string_view text);

enum class FisherData : std::uint8_t {
  kTrainingSet = 0,  // D_k + M_{k-1}: everything session k trained on (default)
  kNewSamples = 1,   // D_k only
};

const char* fisher_data_name(FisherData data);  // "training-set", "new"
Result<FisherData> parse_fisher_data(std::string_view text);

enum class FisherScale : std::uint8_t {
  kRaw = 0,      // F_k as computed (paper)
  kMeanOne = 1,  // F_k / mean(F_k)
};

const char* fisher_scale_name(FisherScale scale);  // "raw", "mean-one"
Result<FisherScale> parse_fisher_scale(std::string_view text);

struct ConsolidationConfig {
  double lambda = 200.0;  // weight of the penalty (paper's best of 80, 100, 200)
  FisherMode fisher_mode = FisherMode::kReplace;
  double gamma = 0.9;  // online decay of the old Fisher, in [0, 1]
  FisherData fisher_data = FisherData::kTrainingSet;
  FisherScale fisher_scale = FisherScale::kRaw;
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

  // End of a session: F and the anchor from fisher_new (scaled by the FisherScale) and params
  // (theta^k) by the FisherMode (file comment); the first session sets F = fisher_new, anchor =
  // params. Both n_params.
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
