// SPDX-License-Identifier: Apache-2.0
// The graph translation module (GTM, algorithm.md section 3): from the edges E of G_t (N x N,
// one-hot or soft) and the time t it predicts, for every evaluated node i, the distribution p_i
// over its parent at t + dt. Gtm<Scalar> owns the flat parameter vector (ParamLayout) and a
// workspace, runs the fast forward pass (X = identity is never multiplied, see gtm_forward.cpp)
// and the hand-written backward pass of L_model (batch size 1). float is for training and
// inference, double for gradient checks. Not thread-safe: one model per thread.
#pragma once

#include <cstdint>

#include <Eigen/Core>

#include "streak/model/detail/gtm_workspace.hpp"
#include "streak/model/dynamic_mask.hpp"
#include "streak/model/param_layout.hpp"
#include "streak/scene/types.hpp"

namespace streak::model {

// The result of a forward pass: read-only views into the model's workspace, valid until the
// next forward pass on that model (copy what must outlive it). Matrices are N x N, stored
// row-major (row i, the distribution of node i's parent, is contiguous).
template <class Scalar>
struct GtmOutput {
  using MatrixView = Eigen::Map<const detail::RowMatrixX<Scalar>>;
  using VectorView = Eigen::Map<const Eigen::Matrix<Scalar, Eigen::Dynamic, 1>>;

  explicit GtmOutput(const detail::GtmWorkspace<Scalar>& ws)
      : probabilities(ws.probabilities.data(), ws.n, ws.n),
        importance(ws.importance.data(), ws.n, ws.n),
        logits(ws.logits.data(), ws.n, ws.n),
        features(ws.features.data(), ws.features.size()) {}

  // N x N. Row i of an evaluated node: softmax of z_i over the j with D[i][j] = 1 (0 elsewhere),
  // summing to 1. Any other row is a copy of the input row E_i.
  MatrixView probabilities;
  MatrixView importance;  // N x N, a_ij (raw importance, step 3)
  MatrixView logits;      // N x N, z_ij (computed for all pairs; only evaluated rows are used)
  // 54: f(s) = [ (1/N) sum_i (out_i + in_i) / 2 ; sum_ij E_ij x_ij / sum_ij E_ij ; c(t) ] with
  // out/in from the importance-stage messages m(E). See gtm_forward.cpp for the choice.
  VectorView features;
};

template <class Scalar>
class Gtm {
 public:
  using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;

  // A model over mask.n_nodes() nodes, initialised like PyTorch's nn.Linear from seed
  // (init_params, rounded to Scalar).
  Gtm(DynamicMask mask, std::uint64_t seed);
  // A model with the given parameters (n_params for mask.n_nodes() nodes).
  Gtm(DynamicMask mask, const Vector& params);

  const ParamLayout& layout() const { return layout_; }
  const DynamicMask& mask() const { return mask_; }
  std::int32_t n_nodes() const { return layout_.n_nodes(); }
  Eigen::Index n_params() const { return layout_.n_params(); }

  Vector& params() { return params_; }  // n_params; resize is not allowed
  const Vector& params() const { return params_; }
  ParamViews<Scalar> blocks() { return ParamViews<Scalar>(layout_, params_.data()); }
  ParamViews<const Scalar> blocks() const {
    return ParamViews<const Scalar>(layout_, params_.data());
  }

  // Forward pass on edges (N x N, entries in [0, 1], one-hot rows or probabilities) at grid time
  // time_min. The views stay valid until the next forward pass on this model.
  GtmOutput<Scalar> forward(const Eigen::Ref<const Matrix>& edges, double time_min);
  // Views of the last forward pass's results.
  GtmOutput<Scalar> output() const { return GtmOutput<Scalar>(workspace_); }

  // L_model of the last forward pass: the mean over evaluated nodes i of the cross-entropy of
  // the masked softmax of z_i against target[i]. target has size N; for an evaluated node its
  // entry must be an allowed parent (D[i][target[i]] = 1).
  //
  // The paper's L_model also names a class loss and a context loss. In the GTM the node classes
  // are not predicted (X is the fixed identity) and the context is the given time encoding c(t),
  // so both terms are constant in the parameters and add no gradient: they are not computed.
  Scalar loss(const scene::ParentVector& target) const;

  // forward(edges, time_min), then L_model and its gradient with respect to every parameter
  // (the per-sample gradient: batch size 1). grad (n_params) is overwritten. Returns L_model.
  Scalar loss_and_gradient(const Eigen::Ref<const Matrix>& edges, const scene::ParentVector& target,
                           double time_min, Eigen::Ref<Vector> grad);

  // A teacher's output for the same input, for distillation (replay.hpp): its probabilities
  // (N x N row-major, as GtmOutput::probabilities; evaluated rows are read) and the weight alpha
  // of the term alpha L_soft, L_soft = mean over evaluated i of sum_j -q_ij log p_ij.
  struct SoftTarget {
    const Scalar* probabilities = nullptr;  // N x N row-major
    Scalar weight = 0;
  };
  // L_soft of the last forward pass against soft.probabilities.
  Scalar soft_loss(const SoftTarget& soft) const;
  // loss_and_gradient with the gradient of L_model + soft.weight L_soft. Returns L_model.
  Scalar loss_and_gradient(const Eigen::Ref<const Matrix>& edges, const scene::ParentVector& target,
                           const SoftTarget& soft, double time_min, Eigen::Ref<Vector> grad);

  // Argmax of the last forward pass's probabilities per row (kNoParent for a root). Size N.
  scene::ParentVector predicted_parents() const;

 private:
  void check_target(const scene::ParentVector& target) const;

  ParamLayout layout_;
  DynamicMask mask_;
  Vector params_;
  detail::GtmWorkspace<Scalar> workspace_;
};

extern template class Gtm<float>;
extern template class Gtm<double>;

}  // namespace streak::model
