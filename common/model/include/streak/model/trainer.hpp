// SPDX-License-Identifier: Apache-2.0
// Online training of the GTM (algorithm.md section 3: Adam, batch size 1). GtmTrainer holds the
// Adam state and a gradient buffer for one float model. Two ways to use it:
//   - train_step(sample, extra, weight): weight x the L_model gradient (a replay sample's loss
//     factor; 1 = plain), plus an optional extra term's gradient (the EWC penalty of section 4,
//     never weighted) added by a callback, then one Adam update;
//   - compute_gradient(sample), edit gradient() as needed, apply_gradient(): the same in steps.
// compute_gradient alone is the per-sample gradient of L_model the Fisher squares.
#pragma once

#include <functional>

#include <Eigen/Core>

#include "streak/model/adam.hpp"
#include "streak/model/gtm.hpp"
#include "streak/scene/types.hpp"

namespace streak::model {

class GtmTrainer {
 public:
  using Vector = Eigen::VectorXf;
  using Matrix = Eigen::MatrixXf;
  // Adds the gradient of an extra loss term at params (n_params) into grad (n_params).
  using ExtraGradient = std::function<void(const Vector& params, Vector& grad)>;

  // model must outlive the trainer. Adam state starts at zero.
  explicit GtmTrainer(Gtm<float>& model, AdamRule rule = AdamRule{});

  using SoftTarget = Gtm<float>::SoftTarget;

  // L_model of sample (before: one-hot input edges, after: target parents, time_min: t) at the
  // current parameters; its gradient (with soft's term when given) is written to gradient(). No
  // update.
  float compute_gradient(const scene::Sample& sample, const SoftTarget* soft = nullptr);
  // One Adam step on the model's parameters with gradient().
  void apply_gradient();
  // compute_gradient(sample, soft), gradient() *= weight (unless 1), then extra(params,
  // gradient()) if set, then apply_gradient. Returns the unweighted L_model before the update (no
  // penalty or soft term included).
  float train_step(const scene::Sample& sample, const ExtraGradient& extra = {},
                   float weight = 1.0f, const SoftTarget* soft = nullptr);

  Gtm<float>& model() { return model_; }
  const AdamRule& rule() const { return rule_; }
  Vector& gradient() { return gradient_; }  // n_params
  const AdamState<float>& adam_state() const { return adam_; }
  // Replaces the Adam state (e.g. from a checkpoint); m and v must have n_params entries.
  void set_adam_state(AdamState<float> state);

 private:
  Gtm<float>& model_;
  AdamRule rule_;
  AdamState<float> adam_;
  Vector gradient_;  // n_params
  Matrix edges_;     // N x N, one-hot input of the current sample
};

}  // namespace streak::model
