// SPDX-License-Identifier: Apache-2.0
// Hand-written backward pass of L_model through the fast GTM forward pass (gtm_forward.cpp),
// batch size 1: the per-sample gradient the trainer feeds to Adam and the Fisher squares.
// Layers are undone in reverse order, with the forward's row / column / pair split, and x is
// never formed here either (x = W2 h1 + b2 is folded into W2 as in the forward):
//   logits      z = U2 relu(P_u) + u2                      -> dU2, du2, dP_u
//   U1 on m(a)  P_u = row(out_a, in_a) + col(in_a, out_a) + W_eff,u h1 + U1_c c + u1 + U1_x b2
//                                                           -> dU1 row/col/context, du1,
//                                                              g_out_a, g_in_a (N x h)
//   messages    out_a = out_ha W2^T + (a 1) b2^T, out_ha_i = sum_k a_ik h1_ik (in_a likewise)
//               -> da_ij = h1_ij . (r_i + c_j) + g_out_a_i . b2 + g_in_a_j . b2 and
//                  dh1_ij += a_ij (r_i + c_j), with r = g_out_a W2, c = g_in_a W2 (N x h)
//   importance  a = V2 relu(P_v) + v2 and V1 on m(E): the same with E (no gradient to E)
//   pair blocks W_eff = [V1_x ; U1_x] W2: dW_eff = [dP_v | dP_u]^T h1 (one GEMM) and
//               dh1 += [dP_v | dP_u] W_eff (one GEMM); dV1_x, dU1_x, dW2, db2 from dW_eff
//   influence   h1 = relu(W1[:, i] + W1[:, N + j] + E_ij W1[:, 2N] + b1).
#include <bit>
#include <cstdint>
#include <type_traits>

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

// out[p] = hidden[p] > 0 ? scale * in[p] : 0 for p < size: the gradient through a relu whose
// output is hidden. Written with a bit mask instead of a branch or Eigen's select (both scalar,
// and branchy on the ~50% random sign pattern): this form the compiler vectorises, ~30x faster.
// out may alias in.
template <class Scalar>
void relu_gate(const Scalar* hidden, const Scalar* in, Scalar scale, Scalar* out,
               Eigen::Index size) {
  using Bits = std::conditional_t<sizeof(Scalar) == 4, std::uint32_t, std::uint64_t>;
  for (Eigen::Index p = 0; p < size; ++p) {
    const Bits keep = Bits(0) - static_cast<Bits>(hidden[p] > Scalar(0));  // all ones or zero
    out[p] = std::bit_cast<Scalar>(std::bit_cast<Bits>(scale * in[p]) & keep);
  }
}

// grad_pre(:, d) = relu_gate(hidden(:, d), scale(0, d) grad_out): the relu under a 1 x h layer
// `scale` whose output gradient per pair is grad_out (N^2).
template <class Scalar, class HiddenBlock, class GradBlock, class ScaleMap>
void relu_backward(const HiddenBlock& hidden, const ScaleMap& scale,
                   const Eigen::Matrix<Scalar, Eigen::Dynamic, 1>& grad_out, GradBlock grad_pre) {
  for (Eigen::Index d = 0; d < kHidden; ++d) {
    relu_gate(hidden.col(d).data(), grad_out.data(), scale(0, d), grad_pre.col(d).data(),
              grad_out.size());
  }
}

// Backward of the messages of x = h1 W2^T + b2 weighted by `weights` (N x N), given dL/dout and
// dL/din (N x h): adds their W2 and b2 gradients, leaves r = grad_out W2 and c = grad_in W2 in
// ws.row_grad / ws.col_grad (so dL/dh1_ij gets weights_ij (r_i + c_j)), and returns the
// per-row and per-column constant dL/dweights_ij parts g_out_i . b2 and g_in_j . b2 through
// row_const / col_const (N each).
template <class Scalar, class W2Map, class B2Map, class GradW2Map, class GradB2Map>
void messages_of_x_backward(const ConstPairMap<Scalar>& weights, const W2Map& w2, const B2Map& b2,
                            const MatrixX<Scalar>& out_h, const MatrixX<Scalar>& in_h,
                            const MatrixX<Scalar>& grad_out, const MatrixX<Scalar>& grad_in,
                            GradW2Map& grad_w2, GradB2Map& grad_b2, GtmWorkspace<Scalar>& ws,
                            Eigen::Matrix<Scalar, Eigen::Dynamic, 1>* row_const,
                            Eigen::Matrix<Scalar, Eigen::Dynamic, 1>* col_const) {
  grad_w2.noalias() += grad_out.transpose() * out_h;
  grad_w2.noalias() += grad_in.transpose() * in_h;
  grad_b2.noalias() += grad_out.transpose() * weights.rowwise().sum();
  grad_b2.noalias() += grad_in.transpose() * weights.colwise().sum().transpose();
  ws.row_grad.noalias() = grad_out * w2;
  ws.col_grad.noalias() = grad_in * w2;
  if (row_const != nullptr) row_const->noalias() = grad_out * b2;
  if (col_const != nullptr) col_const->noalias() = grad_in * b2;
}

}  // namespace

template <class Scalar>
void backward_pass(const ParamLayout& layout, const Scalar* params, const DynamicMask& mask,
                   const scene::ParentVector& target, const Scalar* teacher, Scalar soft_weight,
                   GtmWorkspace<Scalar>& ws, Scalar* grad) {
  using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  const Eigen::Index n = layout.n_nodes();
  const Eigen::Index h = kHidden;
  STREAK_CHECK(ws.n == n && mask.n_nodes() == n, "workspace and mask must match N");
  STREAK_CHECK(static_cast<Eigen::Index>(target.size()) == n, "target must have size N");
  STREAK_CHECK(mask.n_evaluated() > 0, "L_model needs at least one evaluated node");
  const ParamViews<const Scalar> w(layout, params);
  ParamViews<Scalar> g(layout, grad);
  g.w2.setZero();  // W2 and b2 collect contributions from several places
  g.b2.setZero();

  // dL/dz_ij = (p_ij - [j = target_i]) / n_evaluated on evaluated rows, 0 elsewhere; the soft
  // term adds soft_weight (p_ij - q_ij) / n_evaluated (q_i sums to 1 over the allowed j, where
  // p_i lives too).
  PairMap<Scalar> grad_z(ws.grad_logits.data(), n, n);
  grad_z.setZero();
  const Scalar inv_count = Scalar(1) / static_cast<Scalar>(mask.n_evaluated());
  const ConstPairMap<Scalar> q(teacher, n, teacher != nullptr ? n : 0);
  for (const std::int32_t i : mask.evaluated_rows()) {
    grad_z.row(i) = ws.probabilities.row(i) * inv_count;
    grad_z(i, target[static_cast<std::size_t>(i)]) -= inv_count;
    if (teacher != nullptr) {
      grad_z.row(i) += (soft_weight * inv_count) * (ws.probabilities.row(i) - q.row(i));
    }
  }

  // Logit layer and U1 (except its x_ij block).
  auto hidden_u = ws.hidden_vu.rightCols(h);
  auto grad_pu = ws.grad_vu.rightCols(h);
  g.u2.noalias() = ws.grad_logits.transpose() * hidden_u;  // (1 x N^2) * (N^2 x h)
  g.u2_bias[0] = ws.grad_logits.sum();
  relu_backward(hidden_u, w.u2, ws.grad_logits, grad_pu);
  message_layer_backward(grad_pu, w.u1, ws.out_a, ws.in_a, g.u1, g.u1_bias, ws.grad_out_a,
                         ws.grad_in_a, ws);

  // Messages weighted by a. dh1 starts here: grad_h1 = a_ij (r_i + c_j).
  const ConstPairMap<Scalar> a_map(ws.importance.data(), n, n);
  Vector row_const(n), col_const(n);
  messages_of_x_backward(a_map, w.w2, w.b2, ws.out_ha, ws.in_ha, ws.grad_out_a, ws.grad_in_a, g.w2,
                         g.b2, ws, &row_const, &col_const);
  PairMap<Scalar> grad_a(ws.grad_importance.data(), n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    grad_a.row(i).array() = col_const.transpose().array() + row_const[i];
  }
  for (Eigen::Index d = 0; d < h; ++d) {
    const ConstPairMap<Scalar> h1_unit(ws.h1.col(d).data(), n, n);
    PairMap<Scalar> gh_unit(ws.grad_h1.col(d).data(), n, n);
    const auto col_term = ws.col_grad.col(d).transpose().array();
    for (Eigen::Index i = 0; i < n; ++i) {
      ws.scratch_row.array() = col_term + ws.row_grad(i, d);
      gh_unit.row(i).array() = a_map.row(i).array() * ws.scratch_row.array();
      grad_a.row(i).array() += h1_unit.row(i).array() * ws.scratch_row.array();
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

  // Messages weighted by E: dh1_ij += E_ij (r_i + c_j); zero edges (most of a one-hot state)
  // are skipped.
  const ConstPairMap<Scalar> edge_map(ws.edges.data(), n, n);
  messages_of_x_backward(edge_map, w.w2, w.b2, ws.out_he, ws.in_he, ws.grad_out_e, ws.grad_in_e,
                         g.w2, g.b2, ws, static_cast<Vector*>(nullptr),
                         static_cast<Vector*>(nullptr));
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < n; ++j) {
      const Scalar e = edge_map(i, j);
      if (e == Scalar(0)) continue;
      ws.grad_h1.row(i * n + j) += e * (ws.row_grad.row(i) + ws.col_grad.row(j));
    }
  }

  // Pair blocks through W_eff = w_pair W2 and bias_eff = w_pair b2 (bias_eff's gradient is that
  // of v1 and u1, already in g): two GEMMs over the pairs, the rest is h x h.
  ws.grad_w_eff.noalias() = ws.grad_vu.transpose() * ws.h1;  // (2h x N^2) * (N^2 x h)
  ws.grad_h1.noalias() += ws.grad_vu * ws.w_eff;             // (N^2 x 2h) * (2h x h)
  g.v1.middleCols(kMsgPair, h).noalias() = ws.grad_w_eff.topRows(h) * w.w2.transpose();
  g.v1.middleCols(kMsgPair, h).noalias() += g.v1_bias * w.b2.transpose();
  g.u1.middleCols(kMsgPair, h).noalias() = ws.grad_w_eff.bottomRows(h) * w.w2.transpose();
  g.u1.middleCols(kMsgPair, h).noalias() += g.u1_bias * w.b2.transpose();
  g.w2.noalias() += ws.w_pair.transpose() * ws.grad_w_eff;
  g.b2.noalias() += ws.w_pair.topRows(h).transpose() * g.v1_bias;
  g.b2.noalias() += ws.w_pair.bottomRows(h).transpose() * g.u1_bias;

  // First influence layer: relu, then pre1(ij) = W1(:, i) + W1(:, N + j) + E_ij W1(:, 2N) + b1
  // gives sums over j, over i and E-weighted sums.
  relu_gate(ws.h1.data(), ws.grad_h1.data(), Scalar(1), ws.grad_h1.data(), ws.h1.size());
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
                                   const scene::ParentVector&, const float*, float,
                                   GtmWorkspace<float>&, float*);
template void backward_pass<double>(const ParamLayout&, const double*, const DynamicMask&,
                                    const scene::ParentVector&, const double*, double,
                                    GtmWorkspace<double>&, double*);

}  // namespace streak::model::detail
