// SPDX-License-Identifier: Apache-2.0
// The GTM's fast forward pass (algorithm.md section 3). Three rewrites of the plain formulas,
// each exact in real arithmetic (tests/numeric/model/gtm_reference.hpp holds the plain formulas
// and the test that the two agree):
//  1. X = identity: W1 [X_i ; X_j ; E_ij] = W1[:, i] + W1[:, N + j] + E_ij W1[:, 2N], so no
//     identity product and no (2N+1)-wide input is ever formed.
//  2. V1 m_ij(w) = (V1_out_i out_i + V1_in_i in_i) + (V1_in_j in_j + V1_out_j out_j) + V1_x x_ij
//     + V1_c c: a per-row part (N x h), a per-column part (N x h), a per-pair part and a
//     constant; U1 the same. The x_ij blocks of V1 and U1 are stacked into one 2h x h matrix.
//  3. x_ij = W2 h1_ij + b2 is only used linearly (in the per-pair parts and in the messages), so
//     it is never formed: V1_x x_ij = (V1_x W2) h1_ij + V1_x b2, and
//     out_i = sum_k w_ik x_ik = W2 (sum_k w_ik h1_ik) + b2 sum_k w_ik (in_i likewise).
// What remains per pair is one (N^2 x h) * (h x 2h) GEMM and elementwise work. Pair tensors are
// N^2 x h with row p = i N + j (see detail/gtm_workspace.hpp).
#include <cmath>
#include <limits>

#include "detail/gtm_passes.hpp"
#include "streak/core/check.hpp"
#include "streak/model/time_context.hpp"

namespace streak::model::detail {

namespace {

template <class Scalar>
using MatrixX = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;

// row_part (N x h), col_part (N x h) and stage_bias (h) of a message layer whose first weight is
// w (h x 114) and bias b (h), for messages built from out, in (N x h) and context (14).
template <class Scalar, class WeightMap, class BiasMap>
void message_layer_parts(const WeightMap& w, const BiasMap& b, const MatrixX<Scalar>& out,
                         const MatrixX<Scalar>& in, GtmWorkspace<Scalar>& ws) {
  const Eigen::Index h = kHidden;
  ws.row_part.noalias() = out * w.middleCols(kMsgOutRow, h).transpose();
  ws.row_part.noalias() += in * w.middleCols(kMsgInRow, h).transpose();
  ws.col_part.noalias() = in * w.middleCols(kMsgInCol, h).transpose();
  ws.col_part.noalias() += out * w.middleCols(kMsgOutCol, h).transpose();
  ws.stage_bias.noalias() = w.middleCols(kMsgContext, kContext) * ws.context;
  ws.stage_bias += b;
}

// Column d of pre (N^2, seen as N x N) += row_part(i, d) + col_part(j, d) + stage_bias(d), then
// relu, for d in [0, h). pre points at h adjacent columns of an N^2-row matrix.
template <class Scalar, class PreBlock>
void add_parts_relu(PreBlock pre, const GtmWorkspace<Scalar>& ws) {
  const Eigen::Index n = ws.n;
  for (Eigen::Index d = 0; d < kHidden; ++d) {
    PairMap<Scalar> unit(pre.col(d).data(), n, n);
    const auto col_term = ws.col_part.col(d).transpose().array();
    for (Eigen::Index i = 0; i < n; ++i) {
      const Scalar row_term = ws.row_part(i, d) + ws.stage_bias[d];
      unit.row(i).array() = (unit.row(i).array() + col_term + row_term).max(Scalar(0));
    }
  }
}

}  // namespace

template <class Scalar>
void weighted_messages(const ConstPairMap<Scalar>& weights, const MatrixX<Scalar>& values,
                       MatrixX<Scalar>& out, MatrixX<Scalar>& in,
                       Eigen::Matrix<Scalar, 1, Eigen::Dynamic>& scratch_row) {
  const Eigen::Index n = weights.rows();
  STREAK_CHECK(values.rows() == n * n && values.cols() == kHidden, "values must be N^2 x h");
  STREAK_CHECK(out.rows() == n && in.rows() == n, "messages must be N x h");
  for (Eigen::Index d = 0; d < kHidden; ++d) {
    ConstPairMap<Scalar> unit(values.col(d).data(), n, n);
    scratch_row.setZero();
    for (Eigen::Index i = 0; i < n; ++i) {
      const auto product = weights.row(i).array() * unit.row(i).array();
      out(i, d) = product.sum();
      scratch_row.array() += product;
    }
    in.col(d) = scratch_row.transpose();
  }
}

namespace {

// weighted_messages for a mostly-zero weight matrix: visits only the non-zero entries.
template <class Scalar>
void sparse_weighted_messages(const ConstPairMap<Scalar>& weights, const MatrixX<Scalar>& values,
                              MatrixX<Scalar>& out, MatrixX<Scalar>& in) {
  const Eigen::Index n = weights.rows();
  out.setZero();
  in.setZero();
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < n; ++j) {
      const Scalar weight = weights(i, j);
      if (weight == Scalar(0)) continue;
      out.row(i) += weight * values.row(i * n + j);
      in.row(j) += weight * values.row(i * n + j);
    }
  }
}

// Messages of x = h1 W2^T + b2 (N x h each) from those of h1 (out_h, in_h: N x h):
// out = out_h W2^T + (w 1) b2^T and in = in_h W2^T + (w^T 1) b2^T.
template <class Scalar, class W2Map, class B2Map>
void messages_of_x(const ConstPairMap<Scalar>& weights, const W2Map& w2, const B2Map& b2,
                   const MatrixX<Scalar>& out_h, const MatrixX<Scalar>& in_h, MatrixX<Scalar>& out,
                   MatrixX<Scalar>& in) {
  out.noalias() = out_h * w2.transpose();
  out.noalias() += weights.rowwise().sum() * b2.transpose();
  in.noalias() = in_h * w2.transpose();
  in.noalias() += weights.colwise().sum().transpose() * b2.transpose();
}

}  // namespace

template <class Scalar>
void forward_pass(const ParamLayout& layout, const Scalar* params, const DynamicMask& mask,
                  const Eigen::Ref<const MatrixX<Scalar>>& edges, double time_min,
                  GtmWorkspace<Scalar>& ws) {
  const Eigen::Index n = layout.n_nodes();
  const Eigen::Index h = kHidden;
  STREAK_CHECK(edges.rows() == n && edges.cols() == n, "edges must be N x N");
  STREAK_CHECK(ws.n == n && mask.n_nodes() == n, "workspace and mask must match N");
  const ParamViews<const Scalar> w(layout, params);

  ws.edges = edges;
  ws.context = time_context(time_min).template cast<Scalar>();
  const ConstPairMap<Scalar> edge_map(ws.edges.data(), n, n);

  // 1. Influence, first layer: h1(ij) = relu(W1[:, i] + b1 + W1[:, N + j] + E_ij W1[:, 2N]).
  ws.w1_t = w.w1.transpose();
  for (Eigen::Index d = 0; d < h; ++d) {
    PairMap<Scalar> unit(ws.h1.col(d).data(), n, n);
    const auto col_term = ws.w1_t.col(d).segment(n, n).transpose().array();
    const Scalar edge_weight = ws.w1_t(2 * n, d);
    for (Eigen::Index i = 0; i < n; ++i) {
      const Scalar row_term = ws.w1_t(i, d) + w.b1[d];
      unit.row(i).array() =
          (ws.edges.row(i).array() * edge_weight + col_term + row_term).max(Scalar(0));
    }
  }

  // 2. Messages with w = E; the per-pair products of both message layers in one GEMM on h1.
  // A one-hot state has about N non-zero edges of N^2: sum only those.
  const auto n_edges = (ws.edges.array() != Scalar(0)).count();
  if (n_edges * 8 <= n * n) {
    sparse_weighted_messages(edge_map, ws.h1, ws.out_he, ws.in_he);
  } else {
    weighted_messages(edge_map, ws.h1, ws.out_he, ws.in_he, ws.scratch_row);
  }
  messages_of_x(edge_map, w.w2, w.b2, ws.out_he, ws.in_he, ws.out_e, ws.in_e);
  ws.w_pair.topRows(h) = w.v1.middleCols(kMsgPair, h);
  ws.w_pair.bottomRows(h) = w.u1.middleCols(kMsgPair, h);
  ws.w_eff.noalias() = ws.w_pair * w.w2;
  ws.bias_eff.noalias() = ws.w_pair * w.b2;
  ws.hidden_vu.noalias() = ws.h1 * ws.w_eff.transpose();  // (N^2 x h) * (h x 2h)

  // 3. Importance a_ij = V2 relu(V1 m_ij(E) + v1) + v2.
  message_layer_parts(w.v1, w.v1_bias, ws.out_e, ws.in_e, ws);
  ws.stage_bias += ws.bias_eff.head(h);
  add_parts_relu(ws.hidden_vu.leftCols(h), ws);
  ws.importance.noalias() = ws.hidden_vu.leftCols(h) * w.v2.transpose();
  ws.importance.array() += w.v2_bias[0];

  // 4. Logits z_ij = U2 relu(U1 m_ij(a) + u1) + u2.
  const ConstPairMap<Scalar> importance_map(ws.importance.data(), n, n);
  weighted_messages(importance_map, ws.h1, ws.out_ha, ws.in_ha, ws.scratch_row);
  messages_of_x(importance_map, w.w2, w.b2, ws.out_ha, ws.in_ha, ws.out_a, ws.in_a);
  message_layer_parts(w.u1, w.u1_bias, ws.out_a, ws.in_a, ws);
  ws.stage_bias += ws.bias_eff.tail(h);
  add_parts_relu(ws.hidden_vu.rightCols(h), ws);
  ws.logits.noalias() = ws.hidden_vu.rightCols(h) * w.u2.transpose();
  ws.logits.array() += w.u2_bias[0];

  // 5. Output: masked softmax on evaluated rows (masked logits are -inf), input copied elsewhere.
  const ConstPairMap<Scalar> logit_map(ws.logits.data(), n, n);
  ws.probabilities = ws.edges;
  constexpr Scalar kMinusInf = -std::numeric_limits<Scalar>::infinity();
  for (const std::int32_t i : mask.evaluated_rows()) {
    const auto allowed = ws.mask.row(i).array() > Scalar(0);
    const Scalar top = allowed.select(logit_map.row(i).array(), kMinusInf).maxCoeff();
    auto row = ws.probabilities.row(i).array();
    // Masked entries: min(., 0) keeps exp finite (a masked logit may exceed `top`), the mask
    // product zeroes them. Allowed entries are <= top, so min does not touch them. All
    // vectorised (Eigen 3.4's select is not).
    row = (logit_map.row(i).array() - top).min(Scalar(0)).exp() * ws.mask.row(i).array();
    const Scalar total = row.sum();
    row /= total;
    ws.log_normalizer[i] = top + std::log(total);
  }

  // Sample feature f(s) for the memory buffer (algorithm.md section 4), from this pass's
  // importance-stage messages m(E):
  //   node part  (h) = (1/N) sum_i (out_i + in_i) / 2     (mean node embedding)
  //   edge part  (h) = sum_ij E_ij x_ij / sum_ij E_ij     (mean influence over the edges of G_t;
  //                                                        soft edges weight by E; 0 if no edge)
  //   time part (14) = c(t).
  // Note: sum_i in_i = sum_i out_i = sum_ij E_ij x_ij, so the node part equals the edge part
  // times sum(E) / N: for one-hot states (fixed number of roots) the two blocks are the same
  // direction. Kept as specified; a consumer that wants more spread can reweight the blocks.
  auto& features = ws.features;
  const auto total_out = ws.out_e.colwise().sum().transpose();
  const auto total_in = ws.in_e.colwise().sum().transpose();
  features.head(h) = (total_out + total_in) / (Scalar(2) * static_cast<Scalar>(n));
  const Scalar edge_mass = ws.edges.sum();
  if (edge_mass > Scalar(0)) {
    features.segment(h, h) = total_out / edge_mass;
  } else {
    features.segment(h, h).setZero();
  }
  features.tail(kContext) = ws.context;
}

template <class Scalar>
Scalar loss_from_forward(const DynamicMask& mask, const scene::ParentVector& target,
                         const GtmWorkspace<Scalar>& ws) {
  const Eigen::Index n = ws.n;
  STREAK_CHECK(mask.n_evaluated() > 0, "L_model needs at least one evaluated node");
  const ConstPairMap<Scalar> logit_map(ws.logits.data(), n, n);
  // Cross-entropy of the masked softmax: log sum_j exp z_ij - z_i,target, accumulated in double.
  double total = 0.0;
  for (const std::int32_t i : mask.evaluated_rows()) {
    const std::int32_t t = target[static_cast<std::size_t>(i)];
    total += static_cast<double>(ws.log_normalizer[i] - logit_map(i, t));
  }
  return static_cast<Scalar>(total / mask.n_evaluated());
}

template <class Scalar>
Scalar soft_loss_from_forward(const DynamicMask& mask, const Scalar* teacher,
                              const GtmWorkspace<Scalar>& ws) {
  const Eigen::Index n = ws.n;
  const ConstPairMap<Scalar> logit_map(ws.logits.data(), n, n);
  const ConstPairMap<Scalar> q(teacher, n, n);
  // -q_ij log p_ij = q_ij (log_normalizer_i - z_ij) over the allowed j, in double.
  double total = 0.0;
  for (const std::int32_t i : mask.evaluated_rows()) {
    for (Eigen::Index j = 0; j < n; ++j) {
      if (!mask.allowed(i, static_cast<std::int32_t>(j)) || q(i, j) == Scalar(0)) continue;
      total += static_cast<double>(q(i, j)) *
               static_cast<double>(ws.log_normalizer[i] - logit_map(i, j));
    }
  }
  return static_cast<Scalar>(total / mask.n_evaluated());
}

#define STREAK_INSTANTIATE_FORWARD(Scalar)                                                     \
  template void forward_pass<Scalar>(const ParamLayout&, const Scalar*, const DynamicMask&,    \
                                     const Eigen::Ref<const MatrixX<Scalar>>&, double,         \
                                     GtmWorkspace<Scalar>&);                                   \
  template Scalar loss_from_forward<Scalar>(const DynamicMask&, const scene::ParentVector&,    \
                                            const GtmWorkspace<Scalar>&);                      \
  template Scalar soft_loss_from_forward<Scalar>(const DynamicMask&, const Scalar*,            \
                                                 const GtmWorkspace<Scalar>&);                 \
  template void weighted_messages<Scalar>(const ConstPairMap<Scalar>&, const MatrixX<Scalar>&, \
                                          MatrixX<Scalar>&, MatrixX<Scalar>&,                  \
                                          Eigen::Matrix<Scalar, 1, Eigen::Dynamic>&);
STREAK_INSTANTIATE_FORWARD(float)
STREAK_INSTANTIATE_FORWARD(double)
#undef STREAK_INSTANTIATE_FORWARD

}  // namespace streak::model::detail
