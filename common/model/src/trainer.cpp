// SPDX-License-Identifier: Apache-2.0
// GtmTrainer: one-hot encoding of a sample, gradient of L_model, optional extra term, Adam step.
#include "streak/model/trainer.hpp"

#include <utility>

#include "streak/core/check.hpp"
#include "streak/model/edges.hpp"

namespace streak::model {

GtmTrainer::GtmTrainer(Gtm<float>& model, AdamRule rule)
    : model_(model),
      rule_(rule),
      adam_(AdamState<float>::zeros(model.n_params())),
      gradient_(Vector::Zero(model.n_params())) {}

float GtmTrainer::compute_gradient(const scene::Sample& sample, const SoftTarget* soft) {
  STREAK_CHECK(static_cast<std::int32_t>(sample.before.size()) == model_.n_nodes(),
               "sample.before must have size N");
  one_hot_edges(sample.before, edges_);
  if (soft != nullptr) {
    return model_.loss_and_gradient(edges_, sample.after, *soft, sample.time_min, gradient_);
  }
  return model_.loss_and_gradient(edges_, sample.after, sample.time_min, gradient_);
}

void GtmTrainer::apply_gradient() { rule_.update<float>(model_.params(), gradient_, adam_); }

float GtmTrainer::train_step(const scene::Sample& sample, const ExtraGradient& extra, float weight,
                             const SoftTarget* soft) {
  const float loss = compute_gradient(sample, soft);
  if (weight != 1.0f) gradient_ *= weight;
  if (extra) {
    extra(model_.params(), gradient_);
    STREAK_CHECK(gradient_.size() == model_.n_params(), "extra gradient resized the gradient");
  }
  apply_gradient();
  return loss;
}

void GtmTrainer::set_adam_state(AdamState<float> state) {
  STREAK_CHECK(state.m.size() == model_.n_params() && state.v.size() == model_.n_params(),
               "Adam state must have n_params entries");
  STREAK_CHECK(state.step >= 0, "Adam step count must be non-negative");
  adam_ = std::move(state);
}

}  // namespace streak::model
