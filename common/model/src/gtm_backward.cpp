// SPDX-License-Identifier: Apache-2.0
// Hand-written backward pass of L_model through the fast GTM forward pass (gtm_forward.cpp),
// batch size 1: the per-sample gradient the trainer feeds to Adam and the Fisher squares.
// Layers are undone in reverse order, each with the same row / column / pair split as forward:
//   logits      z = U2 relu(P_u) + u2          -> dU2, du2, dP_u
//   U1 on m(a)  P_u = row(out_a, in_a) + col(in_a, out_a) + U1_x x + U1_c c + u1
//                                               -> dU1 (row/col/context blocks), du1, d out_a, d in_a
//   messages    out_a_i = sum_k a_ik x_ik, in_a_j = sum_k a_kj x_kj
//                                               -> da_ij = x_ij . (d out_a_i + d in_a_j), dx += a ...
//   importance  a = V2 relu(P_v) + v2, V1 on m(E): the same with E (no gradient to E)
//   pair blocks [dV1_x ; dU1_x] = [dP_v | dP_u]^T x and dx += [dP_v | dP_u] [V1_x ; U1_x]
//   influence   x = W2 h1 + b2, h1 = relu(W1[:, i] + W1[:, N + j] + E_ij W1[:, 2N] + b1).
#include "detail/gtm_passes.hpp"
#include "streak/core/check.hpp"

namespace streak::model::detail {

namespace {

template <class Scalar>
using MatrixX = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;

// sum_rows (N x h) row i = sum_j grad(i, j), sum_cols (N x h) row j = sum_i grad(i, j), for each
// of the h adjacent N^2 columns of grad.
template <class Scalar, class GradBlock>
void pair_sums(const GradBlock& grad, GtmWorkspace<Scalar>& ws) {
  const Eigen::Index n = ws.n;
  for (Eigen::Index d = 0; d < kHidden; ++d) {
    ConstPairMap<Scalar> unit(grad.col(d).data(), n, n);
    ws.scratch_row.setZero();
    for (Eigen::Index i = 0; i < n; ++i) {
      ws.sum_rows(i, d) = unit.row(i).sum();
      ws.scratch_row += unit.row(i);
    }
    ws.sum_cols.col(d) = ws.scratch_row.transpose();
  }
}

// Backward of the row, column and constant parts of a message layer (w: h x 114, messages from
// out, in: N x h), given its pre-activation gradient (h adjacent N^2 columns). Writes the
// gradients of those blocks of w (grad_w, h x 114; the x_ij block is left to the fused GEMM),
// of its bias (grad_b, h) and of the messages (grad_out, grad_in: N x h).
template <class Scalar, class GradBlock, class WeightMap, class GradWeightMap, class GradBiasMap>
void message_layer_backward(const GradBlock& grad_pre, const WeightMap& w,
                            const MatrixX<Scalar>& out, const MatrixX<Scalar>& in,
                            GradWeightMap& grad_w, GradBiasMap& grad_b, MatrixX<Scalar>& grad_out,
                            MatrixX<Scalar>& grad_in, GtmWorkspace<Scalar>& ws) {
  const Eigen::Index h = kHidden;
  pair_sums(grad_pre, ws);
  grad_b = ws.sum_rows.colwise().sum().transpose();
  grad_w.middleCols(kMsgOutRow, h).noalias() = ws.sum_rows.transpose() * out;
  grad_w.middleCols(kMsgInRow, h).noalias() = ws.sum_rows.transpose() * in;
  grad_w.middleCols(kMsgInCol, h).noalias() = ws.sum_cols.transpose() * in;
  grad_w.middleCols(kMsgOutCol, h).noalias() = ws.sum_cols.transpose() * out;
  grad_w.middleCols(kMsgContext, kContext).noalias() = grad_b * ws.context.transpose();
  grad_out.noalias() = ws.sum_rows * w.middleCols(kMsgOutRow, h);
  grad_out.noalias() += ws.sum_cols * w.middleCols(kMsgOutCol, h);
  grad_in.noalias() = ws.sum_rows * w.middleCols(kMsgInRow, h);
  grad_in.noalias() += ws.sum_cols * w.middleCols(kMsgInCol, h);
}

// dP = (hidden > 0) ? scale(0, d) * grad_out : 0 for each of the h units: the relu under a
// 1 x h layer `scale` whose output gradient per pair is grad_out (N^2).
template <class Scalar, class HiddenBlock, class GradBlock, class ScaleMap>
void relu_backward(const HiddenBlock& hidden, const ScaleMap& scale,
                   const Eigen::Matrix<Scalar, Eigen::Dynamic, 1>& grad_out, GradBlock grad_pre) {
  for (Eigen::Index d = 0; d < kHidden; ++d) {
    grad_pre.col(d).array() =
        (hidden.col(d).array() > Scalar(0)).select(scale(0, d) * grad_out.array(), Scalar(0));
  }
}

}  // namespace

template <class Scalar>
void backward_pass(const ParamLayout& layout, const Scalar* params, const DynamicMask& mask,
                   const scene::ParentVector& target, GtmWorkspace<Scalar>& ws, Scalar* grad) {
  const Eigen::Index n = layout.n_nodes();
  const Eigen::Index h = kHidden;
  STREAK_CHECK(ws.n == n && mask.n_nodes() == n, "workspace and mask must match N");
  STREAK_CHECK(static_cast<Eigen::Index>(target.size()) == n, "target must have size N");
  STREAK_CHECK(mask.n_evaluated() > 0, "L_model needs at least one evaluated node");
  const ParamViews<const Scalar> w(layout, params);
  ParamViews<Scalar> g(layout, grad);

  // dL/dz_ij = (p_ij - [j = target_i]) / n_evaluated on evaluated rows, 0 elsewhere.
  PairMap<Scalar> grad_z(ws.grad_logits.data(), n, n);
  grad_z.setZero();
  const Scalar inv_count = Scalar(1) / static_cast<Scalar>(mask.n_evaluated());
  for (const std::int32_t i : mask.evaluated_rows()) {
    grad_z.row(i) = ws.probabilities.row(i) * inv_count;
    grad_z(i, target[static_cast<std::size_t>(i)]) -= inv_count;
  }

  // Logit layer and U1 (except its x_ij block).
  auto hidden_u = ws.hidden_vu.rightCols(h);
  auto grad_pu = ws.grad_vu.rightCols(h);
  g.u2.noalias() = ws.grad_logits.transpose() * hidden_u;  // (1 x N^2) * (N^2 x h)
  g.u2_bias[0] = ws.grad_logits.sum();
  relu_backward(hidden_u, w.u2, ws.grad_logits, grad_pu);
  message_layer_backward(grad_pu, w.u1, ws.out_a, ws.in_a, g.u1, g.u1_bias, ws.grad_out_a,
                         ws.grad_in_a, ws);

  // Messages weighted by a: da_ij = x_ij . s_ij and dx_ij = a_ij s_ij with
  // s_ij = d out_a_i + d in_a_j. grad_x starts here.
  const ConstPairMap<Scalar> a_map(ws.importance.data(), n, n);
  PairMap<Scalar> grad_a(ws.grad_importance.data(), n, n);
  grad_a.setZero();
  for (Eigen::Index d = 0; d < h; ++d) {
    const ConstPairMap<Scalar> x_unit(ws.x.col(d).data(), n, n);
    PairMap<Scalar> gx_unit(ws.grad_x.col(d).data(), n, n);
    const auto col_term = ws.grad_in_a.col(d).transpose().array();
    for (Eigen::Index i = 0; i < n; ++i) {
      ws.scratch_row.array() = col_term + ws.grad_out_a(i, d);
      gx_unit.row(i).array() = a_map.row(i).array() * ws.scratch_row.array();
      grad_a.row(i).array() += x_unit.row(i).array() * ws.scratch_row.array();
    }
  }

  // Importance layer and V1 (except its x_ij block).
  auto hidden_v = ws.hidden_vu.leftCols(h);
  auto grad_pv = ws.grad_vu.leftCols(h);
  g.v2.noalias() = ws.grad_importance.transpose() * hidden_v;
  g.v2_bias[0] = ws.grad_importance.sum();
  relu_backward(hidden_v, w.v2, ws.grad_importance, grad_pv);
  message_layer_backward(grad_pv, w.v1, ws.out_e, ws.in_e, g.v1, g.v1_bias, ws.grad_out_e,
                         ws.grad_in_e, ws);

  // Messages weighted by E: dx_ij += E_ij (d out_e_i + d in_e_j). Zero edges are skipped (a
  // one-hot state has about N of N^2).
  const ConstPairMap<Scalar> edge_map(ws.edges.data(), n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < n; ++j) {
      const Scalar e = edge_map(i, j);
      if (e == Scalar(0)) continue;
      ws.grad_x.row(i * n + j) += e * (ws.grad_out_e.row(i) + ws.grad_in_e.row(j));
    }
  }

  // The x_ij blocks of V1 and U1, fused: (2h x N^2) * (N^2 x h) and (N^2 x 2h) * (2h x h).
  ws.grad_w_pair.noalias() = ws.grad_vu.transpose() * ws.x;
  g.v1.middleCols(kMsgPair, h) = ws.grad_w_pair.topRows(h);
  g.u1.middleCols(kMsgPair, h) = ws.grad_w_pair.bottomRows(h);
  ws.grad_x.noalias() += ws.grad_vu * ws.w_pair;

  // Influence: x = h1 W2^T + b2, h1 = relu(pre1).
  g.b2 = ws.grad_x.colwise().sum().transpose();
  g.w2.noalias() = ws.grad_x.transpose() * ws.h1;  // (h x N^2) * (N^2 x h)
  ws.grad_h1.noalias() = ws.grad_x * w.w2;         // (N^2 x h) * (h x h)
  ws.grad_h1.array() = (ws.h1.array() > Scalar(0)).select(ws.grad_h1.array(), Scalar(0));
  // pre1(ij) = W1(:, i) + W1(:, N + j) + E_ij W1(:, 2N) + b1: sums over j, over i, E-weighted.
  pair_sums(ws.grad_h1, ws);
  ws.grad_w1_t.topRows(n) = ws.sum_rows;
  ws.grad_w1_t.middleRows(n, n) = ws.sum_cols;
  ws.grad_w1_t.row(2 * n).setZero();
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < n; ++j) {
      const Scalar e = edge_map(i, j);
      if (e != Scalar(0)) ws.grad_w1_t.row(2 * n) += e * ws.grad_h1.row(i * n + j);
    }
  }
  g.w1 = ws.grad_w1_t.transpose();
  g.b1 = ws.sum_rows.colwise().sum().transpose();
}

template void backward_pass<float>(const ParamLayout&, const float*, const DynamicMask&,
                                   const scene::ParentVector&, GtmWorkspace<float>&, float*);
template void backward_pass<double>(const ParamLayout&, const double*, const DynamicMask&,
                                    const scene::ParentVector&, GtmWorkspace<double>&, double*);

}  // namespace streak::model::detail
