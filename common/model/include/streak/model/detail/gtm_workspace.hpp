// SPDX-License-Identifier: Apache-2.0
// Buffers of one GTM forward and backward pass, allocated once per model (no allocation per
// sample). Implementation detail of Gtm: the layout may change without notice.
//
// Pair tensors are (N^2) x h column-major matrices: row p = i N + j is the ordered pair (i, j),
// column d a hidden unit. So each column d, read as an N x N ROW-major matrix, is the map
// (i, j) -> value of unit d: per-row terms broadcast down rows, per-column terms along them, and
// the big products are (N^2 x h) * (h x 2h)-shaped GEMMs with the long dimension as rows, the
// shape Eigen runs fastest (measured faster than h x N^2 by up to 1.3x here).
#pragma once

#include <cstdint>

#include <Eigen/Core>

#include "streak/model/param_layout.hpp"

namespace streak::model::detail {

template <class Scalar>
using RowMatrixX = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

template <class Scalar>
struct GtmWorkspace {
  using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  using RowVector = Eigen::Matrix<Scalar, 1, Eigen::Dynamic>;

  explicit GtmWorkspace(std::int32_t n_nodes)
      : n(n_nodes),
        edges(n, n),
        mask(n, n),
        probabilities(n, n),
        context(kContext),
        w1_t(2 * n + 1, kHidden),
        w_pair(2 * kHidden, kHidden),
        w_eff(2 * kHidden, kHidden),
        bias_eff(2 * kHidden),
        h1(n * n, kHidden),
        hidden_vu(n * n, 2 * kHidden),
        importance(n * n),
        logits(n * n),
        log_normalizer(n),
        features(kFeatureLength),
        out_he(n, kHidden),
        in_he(n, kHidden),
        out_ha(n, kHidden),
        in_ha(n, kHidden),
        out_e(n, kHidden),
        in_e(n, kHidden),
        out_a(n, kHidden),
        in_a(n, kHidden),
        row_part(n, kHidden),
        col_part(n, kHidden),
        stage_bias(kHidden),
        scratch_row(n),
        grad_logits(n * n),
        grad_importance(n * n),
        grad_vu(n * n, 2 * kHidden),
        grad_h1(n * n, kHidden),
        grad_out_e(n, kHidden),
        grad_in_e(n, kHidden),
        grad_out_a(n, kHidden),
        grad_in_a(n, kHidden),
        row_grad(n, kHidden),
        col_grad(n, kHidden),
        sum_rows(n, kHidden),
        sum_cols(n, kHidden),
        grad_w_eff(2 * kHidden, kHidden),
        grad_w1_t(2 * n + 1, kHidden) {}

  Eigen::Index n;  // N

  // Forward. x_ij = W2 h1_ij + b2 is never stored: every use of x is linear, so it is folded
  // into W2 (see gtm_forward.cpp).
  RowMatrixX<Scalar> edges;          // N x N, E (a row-major copy of the input)
  RowMatrixX<Scalar> mask;           // N x N, D as 0/1 Scalars
  RowMatrixX<Scalar> probabilities;  // N x N, p
  Vector context;                    // 14, c(t)
  Matrix w1_t;                       // (2N+1) x h, W1 transposed: column d contiguous
  Matrix w_pair;                     // 2h x h, [V1 x_ij block ; U1 x_ij block]
  Matrix w_eff;                      // 2h x h, w_pair W2
  Vector bias_eff;                   // 2h, w_pair b2
  Matrix h1;                         // N^2 x h, relu(W1 [X_i ; X_j ; E_ij] + b1)
  Matrix hidden_vu;                  // N^2 x 2h, [relu(V1 m(E) + v1) | relu(U1 m(a) + u1)]
  Vector importance;                 // N^2, a_ij
  Vector logits;                     // N^2, z_ij
  Vector log_normalizer;             // N, log sum_{j: D_ij} exp z_ij (evaluated rows)
  Vector features;                   // 54, f(s)
  Matrix out_he, in_he;              // N x h, messages of h1 with w = E (row i = node i)
  Matrix out_ha, in_ha;              // N x h, messages of h1 with w = a
  Matrix out_e, in_e;                // N x h, out_i and in_i of x with w = E
  Matrix out_a, in_a;                // N x h, the same with w = a
  Matrix row_part, col_part;         // N x h, per-row / per-column parts of a pre-activation
  Vector stage_bias;                 // h, the constant part (context block times c, biases)
  RowVector scratch_row;             // N

  // Backward.
  Vector grad_logits;      // N^2, dL/dz
  Vector grad_importance;  // N^2, dL/da
  Matrix grad_vu;          // N^2 x 2h, dL/d(pre-activations) of the importance and logit layers
  Matrix grad_h1;          // N^2 x h, dL/dh1, then dL/d(pre-activation of the first layer)
  Matrix grad_out_e, grad_in_e, grad_out_a, grad_in_a;  // N x h, dL/d(out, in)
  Matrix row_grad, col_grad;  // N x h, dL/d(out, in) times W2: per-row / per-column dL/dh1 parts
  Matrix sum_rows, sum_cols;  // N x h, sums over j / over i of a pre-activation gradient
  Matrix grad_w_eff;          // 2h x h
  Matrix grad_w1_t;           // (2N+1) x h
};

}  // namespace streak::model::detail
