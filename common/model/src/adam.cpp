// SPDX-License-Identifier: Apache-2.0
// The Adam update rule (PyTorch semantics, see adam.hpp).
#include "streak/model/adam.hpp"

#include <cmath>

#include "streak/core/check.hpp"

namespace streak::model {

AdamRule::AdamRule(AdamConfig config) : config_(config) {
  STREAK_CHECK(config_.learning_rate > 0.0, "Adam needs a positive learning rate");
  STREAK_CHECK(config_.beta1 >= 0.0 && config_.beta1 < 1.0, "beta1 must be in [0, 1)");
  STREAK_CHECK(config_.beta2 >= 0.0 && config_.beta2 < 1.0, "beta2 must be in [0, 1)");
  STREAK_CHECK(config_.epsilon > 0.0, "epsilon must be positive");
}

void AdamRule::set_learning_rate(double learning_rate) {
  STREAK_CHECK(learning_rate > 0.0, "Adam needs a positive learning rate");
  config_.learning_rate = learning_rate;
}

template <class Scalar>
void AdamRule::update(Eigen::Ref<Eigen::Matrix<Scalar, Eigen::Dynamic, 1>> params,
                      const Eigen::Ref<const Eigen::Matrix<Scalar, Eigen::Dynamic, 1>>& grad,
                      AdamState<Scalar>& state) const {
  STREAK_CHECK(grad.size() == params.size(), "grad must have n_params entries");
  STREAK_CHECK(state.m.size() == params.size() && state.v.size() == params.size(),
               "Adam state must have n_params entries");
  state.step += 1;
  const auto step = static_cast<double>(state.step);
  const auto beta1 = static_cast<Scalar>(config_.beta1);
  const auto beta2 = static_cast<Scalar>(config_.beta2);
  const double bias_correction1 = 1.0 - std::pow(config_.beta1, step);
  const double bias_correction2 = 1.0 - std::pow(config_.beta2, step);
  const auto step_size = static_cast<Scalar>(config_.learning_rate / bias_correction1);
  const auto bias_correction2_sqrt = static_cast<Scalar>(std::sqrt(bias_correction2));
  const auto epsilon = static_cast<Scalar>(config_.epsilon);

  // A plain loop that reads like the formula (9,422 entries for HOMER: negligible next to a
  // forward pass), in the order PyTorch applies the operations.
  for (Eigen::Index k = 0; k < params.size(); ++k) {
    const Scalar g = grad[k];
    state.m[k] = beta1 * state.m[k] + (Scalar(1) - beta1) * g;
    state.v[k] = beta2 * state.v[k] + (Scalar(1) - beta2) * g * g;
    params[k] -= step_size * state.m[k] / (std::sqrt(state.v[k]) / bias_correction2_sqrt + epsilon);
  }
}

template void AdamRule::update<float>(Eigen::Ref<Eigen::VectorXf>,
                                      const Eigen::Ref<const Eigen::VectorXf>&,
                                      AdamState<float>&) const;
template void AdamRule::update<double>(Eigen::Ref<Eigen::VectorXd>,
                                       const Eigen::Ref<const Eigen::VectorXd>&,
                                       AdamState<double>&) const;

}  // namespace streak::model
