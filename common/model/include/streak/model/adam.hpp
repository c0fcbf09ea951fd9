// SPDX-License-Identifier: Apache-2.0
// Adam (Kingma & Ba 2015) with PyTorch's torch.optim.Adam semantics (no weight decay, no
// AMSGrad), split into the rule (hyperparameters + the update) and its per-run state (first and
// second moments and the step count) over a flat parameter vector:
//   t += 1; m = b1 m + (1 - b1) g; v = b2 v + (1 - b2) g^2
//   theta -= (lr / (1 - b1^t)) m / (sqrt(v) / sqrt(1 - b2^t) + eps)
// The bias corrections are computed in double and rounded to Scalar, as PyTorch does with its
// Python-float step size. eps = 1e-8 is a normal float, so it does not underflow in float.
#pragma once

#include <cstdint>

#include <Eigen/Core>

namespace streak::model {

template <class Scalar>
struct AdamState {
  using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;

  // Zero moments and step for n_params parameters.
  static AdamState zeros(Eigen::Index n_params) {
    return AdamState{Vector::Zero(n_params), Vector::Zero(n_params), 0};
  }

  Vector m;               // n_params, first moment (exp_avg)
  Vector v;               // n_params, second moment (exp_avg_sq)
  std::int64_t step = 0;  // number of updates applied
};

struct AdamConfig {
  double learning_rate = 1e-3;  // the GTM paper's value
  double beta1 = 0.9;
  double beta2 = 0.999;
  double epsilon = 1e-8;
};

class AdamRule {
 public:
  explicit AdamRule(AdamConfig config = {});

  const AdamConfig& config() const { return config_; }
  void set_learning_rate(double learning_rate);

  // One Adam step: params, grad, state.m and state.v all have n_params entries.
  template <class Scalar>
  void update(Eigen::Ref<Eigen::Matrix<Scalar, Eigen::Dynamic, 1>> params,
              const Eigen::Ref<const Eigen::Matrix<Scalar, Eigen::Dynamic, 1>>& grad,
              AdamState<Scalar>& state) const;

 private:
  AdamConfig config_;
};

extern template void AdamRule::update<float>(Eigen::Ref<Eigen::VectorXf>,
                                             const Eigen::Ref<const Eigen::VectorXf>&,
                                             AdamState<float>&) const;
extern template void AdamRule::update<double>(Eigen::Ref<Eigen::VectorXd>,
                                              const Eigen::Ref<const Eigen::VectorXd>&,
                                              AdamState<double>&) const;

}  // namespace streak::model
