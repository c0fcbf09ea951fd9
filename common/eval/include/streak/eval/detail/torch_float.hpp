// SPDX-License-Identifier: Apache-2.0
// float32 arithmetic in the exact order of the published PyTorch (CPU) code, for results that
// must reproduce its integers bit for bit. Only the row sum needs care: torch's CPU sum over a
// contiguous row (ATen/native/cpu/SumKernel.cpp, cascade_sum -> vectorized_inner_sum / row_sum
// / multi_row_sum) accumulates in float32 with vector lanes and four interleaved accumulators,
// so a plain left-to-right sum can differ in the last bit, and the normalised probabilities that
// the rollout feeds back differ with it. Implementation header: the baselines use it and the
// tests check it; nothing else should.
#pragma once

#include <cstdint>

#include <Eigen/Core>

namespace streak::eval::detail {

// Vector width (floats) of torch's CPU kernels: 16 with AVX-512 (torch's default dispatch on
// such a CPU), 8 with AVX2 or the generic build.
inline constexpr std::int32_t kTorchLanesAvx512 = 16;
inline constexpr std::int32_t kTorchLanesAvx2 = 8;

// Sum of x[0..n) as torch.sum(dim=-1) computes it for one contiguous float32 row of length n,
// with `lanes` floats per vector. n >= 0; lanes is 8 or 16.
float torch_row_sum(const float* x, std::int64_t n, std::int32_t lanes);

// Baseline.step's post-processing, in place on m (N x N): entries where mask (N x N) is 0 take
// the value of edges (N x N), then every row is divided by (its torch_row_sum + 1e-8f).
void replace_masked_and_normalize(Eigen::MatrixXf& m, const Eigen::MatrixXf& edges,
                                  const Eigen::MatrixXf& mask, std::int32_t lanes);

}  // namespace streak::eval::detail
