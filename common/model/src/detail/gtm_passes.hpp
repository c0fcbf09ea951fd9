// SPDX-License-Identifier: Apache-2.0
// The GTM's fast forward and backward passes as free functions over a flat parameter vector and
// a workspace; Gtm<Scalar> (gtm.cpp) wraps them. Defined in gtm_forward.cpp / gtm_backward.cpp,
// instantiated for float and double.
#pragma once

#include <Eigen/Core>

#include "streak/model/detail/gtm_workspace.hpp"
#include "streak/model/dynamic_mask.hpp"
#include "streak/model/gtm.hpp"
#include "streak/model/param_layout.hpp"
#include "streak/scene/types.hpp"

namespace streak::model::detail {

template <class Scalar>
using PairMap = Eigen::Map<RowMatrixX<Scalar>>;  // one N^2 column seen as N x N, (i, j)
template <class Scalar>
using ConstPairMap = Eigen::Map<const RowMatrixX<Scalar>>;

// Fills every forward buffer of ws (results included) from edges (N x N) at time_min.
// params: n_params.
template <class Scalar>
void forward_pass(
    const ParamLayout& layout, const Scalar* params, const DynamicMask& mask,
    const Eigen::Ref<const Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>>& edges,
    double time_min, GtmWorkspace<Scalar>& ws);

// L_model from the forward buffers of ws; target checked by the caller.
template <class Scalar>
Scalar loss_from_forward(const DynamicMask& mask, const scene::ParentVector& target,
                         const GtmWorkspace<Scalar>& ws);

// mean over evaluated i of sum_j -q_ij log p_ij: the cross-entropy of the forward pass's
// distributions p against a teacher's q (N x N row-major, evaluated rows read).
template <class Scalar>
Scalar soft_loss_from_forward(const DynamicMask& mask, const Scalar* teacher,
                              const GtmWorkspace<Scalar>& ws);

// Gradient (n_params, overwritten) of L_model, plus soft_weight x soft_loss_from_forward when
// teacher is not null, from the forward buffers of ws.
template <class Scalar>
void backward_pass(const ParamLayout& layout, const Scalar* params, const DynamicMask& mask,
                   const scene::ParentVector& target, const Scalar* teacher, Scalar soft_weight,
                   GtmWorkspace<Scalar>& ws, Scalar* grad);

// Messages of a pair tensor `values` (N^2 x h) weighted by `weights` (N x N), for every unit d
// at once: out (N x h) row i = sum_k w_ik values_ik, in (N x h) row i = sum_k w_ki values_ki.
template <class Scalar>
void weighted_messages(const ConstPairMap<Scalar>& weights,
                       const Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>& values,
                       Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>& out,
                       Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>& in,
                       Eigen::Matrix<Scalar, 1, Eigen::Dynamic>& scratch_row);

}  // namespace streak::model::detail
