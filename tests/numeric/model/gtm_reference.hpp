// SPDX-License-Identifier: Apache-2.0
// Test only: the GTM written literally from algorithm.md section 3, slow and materialising
// (X = identity as a matrix, the (2N+1)-wide input and the 114-wide message m_ij of every pair).
// It exists to prove the fast pass (common/model/src/gtm_forward.cpp) computes the same numbers.
#pragma once

#include <cmath>
#include <vector>

#include <Eigen/Core>

#include "streak/model/dynamic_mask.hpp"
#include "streak/model/gtm.hpp"
#include "streak/model/param_layout.hpp"
#include "streak/model/time_context.hpp"
#include "streak/scene/types.hpp"

namespace streak::model::testing {

template <class Scalar>
struct ReferenceOutput {
  using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  Matrix probabilities;  // N x N
  Matrix importance;     // N x N
  Matrix logits;         // N x N
  Vector features;       // 54
};

// params: n_params for layout; edges: N x N.
template <class Scalar>
ReferenceOutput<Scalar> reference_forward(
    const ParamLayout& layout, const Eigen::Matrix<Scalar, Eigen::Dynamic, 1>& params,
    const DynamicMask& mask, const Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>& edges,
    double time_min) {
  using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  const Eigen::Index n = layout.n_nodes();
  const Eigen::Index h = kHidden;
  const ParamViews<const Scalar> w(layout, params.data());
  const Matrix features_x = Matrix::Identity(n, n);  // X, row i = X_i
  const Vector c = time_context(time_min).template cast<Scalar>();
  const auto relu = [](const Vector& v) -> Vector { return v.cwiseMax(Scalar(0)); };

  // 1. x_ij = W2 relu(W1 [X_i ; X_j ; E_ij] + b1) + b2
  std::vector<Vector> x(static_cast<std::size_t>(n * n));
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < n; ++j) {
      Vector input(2 * n + 1);
      input << features_x.row(i).transpose(), features_x.row(j).transpose(), edges(i, j);
      x[static_cast<std::size_t>(i * n + j)] = w.w2 * relu(w.w1 * input + w.b1) + w.b2;
    }
  }
  const auto pair = [&](Eigen::Index i, Eigen::Index j) -> const Vector& {
    return x[static_cast<std::size_t>(i * n + j)];
  };
  // 2. out_i = sum_k w_ik x_ik, in_i = sum_k w_ki x_ki (h x N, column i).
  const auto messages = [&](const Matrix& weights, Matrix& out, Matrix& in) {
    out = Matrix::Zero(h, n);
    in = Matrix::Zero(h, n);
    for (Eigen::Index i = 0; i < n; ++i) {
      for (Eigen::Index k = 0; k < n; ++k) {
        out.col(i) += weights(i, k) * pair(i, k);
        in.col(i) += weights(k, i) * pair(k, i);
      }
    }
  };
  const auto message = [&](const Matrix& out, const Matrix& in, Eigen::Index i, Eigen::Index j) {
    Vector m(kMessage);
    m << out.col(i), in.col(i), in.col(j), out.col(j), pair(i, j), c;
    return m;
  };

  ReferenceOutput<Scalar> result;
  // 3. a_ij = V2 relu(V1 m_ij(E) + v1) + v2
  Matrix out_e, in_e;
  messages(edges, out_e, in_e);
  result.importance.resize(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < n; ++j) {
      result.importance(i, j) =
          (w.v2 * relu(w.v1 * message(out_e, in_e, i, j) + w.v1_bias))(0, 0) + w.v2_bias[0];
    }
  }
  // 4. z_ij = U2 relu(U1 m_ij(a) + u1) + u2
  Matrix out_a, in_a;
  messages(result.importance, out_a, in_a);
  result.logits.resize(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < n; ++j) {
      result.logits(i, j) =
          (w.u2 * relu(w.u1 * message(out_a, in_a, i, j) + w.u1_bias))(0, 0) + w.u2_bias[0];
    }
  }
  // 5. softmax over allowed j on evaluated rows, input copied elsewhere.
  result.probabilities = edges;
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!mask.evaluated(static_cast<std::int32_t>(i))) continue;
    Scalar total = 0;
    for (Eigen::Index j = 0; j < n; ++j) {
      const bool allowed = mask.allowed(static_cast<std::int32_t>(i), static_cast<std::int32_t>(j));
      result.probabilities(i, j) = allowed ? std::exp(result.logits(i, j)) : Scalar(0);
      total += result.probabilities(i, j);
    }
    result.probabilities.row(i) /= total;
  }
  // f(s) = [mean_i (out_i + in_i) / 2 ; sum E_ij x_ij / sum E_ij ; c]
  Vector edge_mean = Vector::Zero(h);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < n; ++j) edge_mean += edges(i, j) * pair(i, j);
  }
  edge_mean /= edges.sum();
  result.features.resize(kFeatureLength);
  result.features << (out_e + in_e).rowwise().sum() / (Scalar(2) * static_cast<Scalar>(n)),
      edge_mean, c;
  return result;
}

// L_model from reference probabilities: mean over evaluated i of -log p_i(target_i).
template <class Scalar>
Scalar reference_loss(const ReferenceOutput<Scalar>& output, const DynamicMask& mask,
                      const scene::ParentVector& target) {
  Scalar total = 0;
  for (const std::int32_t i : mask.evaluated_rows()) {
    total -= std::log(output.probabilities(i, target[static_cast<std::size_t>(i)]));
  }
  return total / static_cast<Scalar>(mask.n_evaluated());
}

}  // namespace streak::model::testing
