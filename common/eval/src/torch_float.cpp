// SPDX-License-Identifier: Apache-2.0
// torch's CPU float32 row sum, replayed step by step (see detail/torch_float.hpp). The structure
// follows ATen/native/cpu/SumKernel.cpp: a row of n floats is read as n / lanes vectors plus a
// scalar tail; the vectors are summed by row_sum (four interleaved accumulators over a cascade
// of four levels), the tail left to right into a scalar, then the vector's lanes are added to
// that scalar one by one. Rows shorter than one vector take the same row_sum over scalars.
#include "streak/eval/detail/torch_float.hpp"

#include <algorithm>
#include <array>

#include "streak/core/check.hpp"

namespace streak::eval::detail {
namespace {

constexpr std::int32_t kMaxLanes = 16;
constexpr std::int64_t kIlp = 4;        // row_sum's ilp_factor
constexpr std::int64_t kNumLevels = 4;  // multi_row_sum's num_levels

// A "vector" of `lanes` floats (lanes == 1 for the scalar path); unused lanes stay zero.
struct Lanes {
  std::array<float, kMaxLanes> v{};
  void add(const Lanes& o, std::int32_t lanes) {
    for (std::int32_t k = 0; k < lanes; ++k)
      v[static_cast<std::size_t>(k)] += o.v[static_cast<std::size_t>(k)];
  }
};

Lanes load(const float* x, std::int64_t offset, std::int32_t lanes) {
  Lanes out;
  for (std::int32_t k = 0; k < lanes; ++k) {
    out.v[static_cast<std::size_t>(k)] = x[offset + k];
  }
  return out;
}

// c10 CeilLog2: 1 for x <= 2, else ceil(log2(x)).
std::int64_t ceil_log2(std::int64_t x) {
  if (x <= 2) return 1;
  std::int64_t bits = 0;
  for (std::uint64_t v = static_cast<std::uint64_t>(x - 1); v != 0; v >>= 1) ++bits;
  return bits;
}

// multi_row_sum<acc, nrows = 4>: element (i, k) is the vector at x + i * row_stride +
// k * col_stride (offsets in floats), for i in 0..size.
std::array<Lanes, kIlp> multi_row_sum(const float* x, std::int64_t row_stride,
                                      std::int64_t col_stride, std::int64_t size,
                                      std::int32_t lanes) {
  const std::int64_t level_power = std::max<std::int64_t>(4, ceil_log2(size) / kNumLevels);
  const std::int64_t level_step = std::int64_t{1} << level_power;
  const std::int64_t level_mask = level_step - 1;

  std::array<std::array<Lanes, kIlp>, kNumLevels> acc{};
  std::int64_t i = 0;
  for (; i + level_step <= size;) {
    for (std::int64_t j = 0; j < level_step; ++j, ++i) {
      for (std::int64_t k = 0; k < kIlp; ++k) {
        acc[0][static_cast<std::size_t>(k)].add(load(x, i * row_stride + k * col_stride, lanes),
                                                lanes);
      }
    }
    for (std::int64_t j = 1; j < kNumLevels; ++j) {
      for (std::size_t k = 0; k < kIlp; ++k) {
        acc[static_cast<std::size_t>(j)][k].add(acc[static_cast<std::size_t>(j - 1)][k], lanes);
        acc[static_cast<std::size_t>(j - 1)][k] = Lanes{};
      }
      const std::int64_t mask = level_mask << (j * level_power);
      if ((i & mask) != 0) break;
    }
  }
  for (; i < size; ++i) {
    for (std::int64_t k = 0; k < kIlp; ++k) {
      acc[0][static_cast<std::size_t>(k)].add(load(x, i * row_stride + k * col_stride, lanes),
                                              lanes);
    }
  }
  for (std::size_t j = 1; j < kNumLevels; ++j) {
    for (std::size_t k = 0; k < kIlp; ++k) acc[0][k].add(acc[j][k], lanes);
  }
  return acc[0];
}

// row_sum: `size` elements (vectors of `lanes` floats) `stride` floats apart.
Lanes row_sum(const float* x, std::int64_t stride, std::int64_t size, std::int32_t lanes) {
  const std::int64_t size_ilp = size / kIlp;
  auto partial = multi_row_sum(x, stride * kIlp, stride, size_ilp, lanes);
  for (std::int64_t i = size_ilp * kIlp; i < size; ++i)
    partial[0].add(load(x, i * stride, lanes), lanes);
  for (std::size_t k = 1; k < kIlp; ++k) partial[0].add(partial[k], lanes);
  return partial[0];
}

}  // namespace

float torch_row_sum(const float* x, std::int64_t n, std::int32_t lanes) {
  STREAK_CHECK(lanes == kTorchLanesAvx2 || lanes == kTorchLanesAvx512, "lanes must be 8 or 16");
  STREAK_CHECK(n >= 0, "negative length");
  if (n < lanes) {  // scalar_inner_sum
    return 0.0f + row_sum(x, 1, n, 1).v[0];
  }
  // vectorized_inner_sum
  const std::int64_t n_vectors = n / lanes;
  const Lanes vec = row_sum(x, lanes, n_vectors, lanes);
  float total = 0.0f;
  for (std::int64_t k = n_vectors * lanes; k < n; ++k) total += x[k];
  for (std::int32_t k = 0; k < lanes; ++k) total += vec.v[static_cast<std::size_t>(k)];
  return 0.0f + total;  // the output starts at 0 and the kernel accumulates into it
}

void replace_masked_and_normalize(Eigen::MatrixXf& m, const Eigen::MatrixXf& edges,
                                  const Eigen::MatrixXf& mask, std::int32_t lanes) {
  const Eigen::Index n = m.rows();
  STREAK_CHECK(m.cols() == n && edges.rows() == n && edges.cols() == n && mask.rows() == n &&
                   mask.cols() == n,
               "replace_masked_and_normalize: m, edges and mask must all be N x N");
  // result[mask == 0] = edges[mask == 0]
  m = (mask.array() == 0.0f).select(edges.array(), m.array()).matrix();
  // result / (result.sum(-1) + 1e-8): one contiguous row at a time (Eigen is column-major).
  Eigen::VectorXf row(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    row = m.row(i).transpose();
    const float denominator = torch_row_sum(row.data(), n, lanes) + 1e-8f;
    m.row(i) = (row.array() / denominator).matrix().transpose();
  }
}

}  // namespace streak::eval::detail
