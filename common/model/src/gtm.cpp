// SPDX-License-Identifier: Apache-2.0
// Gtm<Scalar>: parameter ownership, entry checks and the wiring of the fast passes.
#include "streak/model/gtm.hpp"

#include <utility>

#include "detail/gtm_passes.hpp"
#include "streak/core/check.hpp"
#include "streak/model/edges.hpp"

namespace streak::model {

template <class Scalar>
Gtm<Scalar>::Gtm(DynamicMask mask, std::uint64_t seed)
    : layout_(mask.n_nodes()),
      mask_(std::move(mask)),
      params_(init_params(layout_, seed).template cast<Scalar>()),
      workspace_(layout_.n_nodes()) {
  workspace_.mask = mask_.matrix().template cast<Scalar>();
}

template <class Scalar>
Gtm<Scalar>::Gtm(DynamicMask mask, const Vector& params)
    : layout_(mask.n_nodes()),
      mask_(std::move(mask)),
      params_(params),
      workspace_(layout_.n_nodes()) {
  STREAK_CHECK(params_.size() == layout_.n_params(), "params must have n_params entries");
  workspace_.mask = mask_.matrix().template cast<Scalar>();
}

template <class Scalar>
GtmOutput<Scalar> Gtm<Scalar>::forward(const Eigen::Ref<const Matrix>& edges, double time_min) {
  STREAK_CHECK(params_.size() == layout_.n_params(), "params were resized");
  detail::forward_pass(layout_, params_.data(), mask_, edges, time_min, workspace_);
  return GtmOutput<Scalar>(workspace_);
}

template <class Scalar>
void Gtm<Scalar>::check_target(const scene::ParentVector& target) const {
  STREAK_CHECK(static_cast<std::int32_t>(target.size()) == n_nodes(), "target must have size N");
  for (const std::int32_t i : mask_.evaluated_rows()) {
    const scene::NodeIndex parent = target[static_cast<std::size_t>(i)];
    STREAK_CHECK(parent >= 0 && parent < n_nodes() && mask_.allowed(i, parent),
                 "an evaluated node's target parent must be allowed by the dynamic mask");
  }
}

template <class Scalar>
Scalar Gtm<Scalar>::loss(const scene::ParentVector& target) const {
  check_target(target);
  return detail::loss_from_forward(mask_, target, workspace_);
}

template <class Scalar>
Scalar Gtm<Scalar>::loss_and_gradient(const Eigen::Ref<const Matrix>& edges,
                                      const scene::ParentVector& target, double time_min,
                                      Eigen::Ref<Vector> grad) {
  STREAK_CHECK(grad.size() == layout_.n_params(), "grad must have n_params entries");
  check_target(target);
  forward(edges, time_min);
  const Scalar value = detail::loss_from_forward(mask_, target, workspace_);
  detail::backward_pass(layout_, params_.data(), mask_, target, static_cast<const Scalar*>(nullptr),
                        Scalar(0), workspace_, grad.data());
  return value;
}

template <class Scalar>
Scalar Gtm<Scalar>::soft_loss(const SoftTarget& soft) const {
  STREAK_CHECK(soft.probabilities != nullptr, "soft_loss: no teacher probabilities");
  return detail::soft_loss_from_forward(mask_, soft.probabilities, workspace_);
}

template <class Scalar>
Scalar Gtm<Scalar>::loss_and_gradient(const Eigen::Ref<const Matrix>& edges,
                                      const scene::ParentVector& target, const SoftTarget& soft,
                                      double time_min, Eigen::Ref<Vector> grad) {
  STREAK_CHECK(grad.size() == layout_.n_params(), "grad must have n_params entries");
  STREAK_CHECK(soft.probabilities != nullptr, "loss_and_gradient: no teacher probabilities");
  check_target(target);
  forward(edges, time_min);
  const Scalar value = detail::loss_from_forward(mask_, target, workspace_);
  detail::backward_pass(layout_, params_.data(), mask_, target, soft.probabilities, soft.weight,
                        workspace_, grad.data());
  return value;
}

template <class Scalar>
scene::ParentVector Gtm<Scalar>::predicted_parents() const {
  return model::predicted_parents(workspace_.probabilities);
}

template class Gtm<float>;
template class Gtm<double>;

}  // namespace streak::model
