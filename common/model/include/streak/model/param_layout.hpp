// SPDX-License-Identifier: Apache-2.0
// The GTM's parameters live in ONE flat vector (n_params values) so that Adam, the Fisher and the
// EWC penalty work on plain vectors. ParamLayout says where each named block (algorithm.md
// section 3: W1 b1 W2 b2 V1 v1 V2 v2 U1 u1 U2 u2) sits in that vector; ParamViews gives
// Eigen::Map views of the blocks over any flat vector of that layout (parameters, gradients,
// Adam moments, Fisher). Every block is stored column-major (Eigen's default), in the order above.
// init_params draws PyTorch nn.Linear default weights from a seeded generator.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>
#include <type_traits>

#include <Eigen/Core>

namespace streak::model {

inline constexpr std::int32_t kHidden = 20;                       // h, every hidden width
inline constexpr std::int32_t kContext = 14;                      // length of the time context c(t)
inline constexpr std::int32_t kMessage = 5 * kHidden + kContext;  // 5h + 14 = 114, length of m_ij
inline constexpr std::int32_t kFeatureLength = 2 * kHidden + kContext;  // 54, sample feature f(s)

// Column ranges of V1 and U1 (h x 114): m_ij = [out_i ; in_i ; in_j ; out_j ; x_ij ; c].
inline constexpr std::int32_t kMsgOutRow = 0 * kHidden;   // out_i, goes with row i
inline constexpr std::int32_t kMsgInRow = 1 * kHidden;    // in_i, goes with row i
inline constexpr std::int32_t kMsgInCol = 2 * kHidden;    // in_j, goes with column j
inline constexpr std::int32_t kMsgOutCol = 3 * kHidden;   // out_j, goes with column j
inline constexpr std::int32_t kMsgPair = 4 * kHidden;     // x_ij, per pair
inline constexpr std::int32_t kMsgContext = 5 * kHidden;  // c, the same for every pair

// The parameter blocks in storage order. Names in files and logs are the spec's symbols.
enum class Block : std::uint8_t {
  kW1 = 0,  // "W1"  h x (2N+1)   influence, first layer   [X_i ; X_j ; E_ij]
  kB1,      // "b1"  h
  kW2,      // "W2"  h x h        influence, second layer
  kB2,      // "b2"  h
  kV1,      // "V1"  h x 114      importance, first layer on m_ij(E)
  kV1Bias,  // "v1"  h
  kV2,      // "V2"  1 x h        importance, second layer
  kV2Bias,  // "v2"  1
  kU1,      // "U1"  h x 114      logits, first layer on m_ij(a)
  kU1Bias,  // "u1"  h
  kU2,      // "U2"  1 x h        logits, second layer
  kU2Bias,  // "u2"  1
};
inline constexpr std::size_t kBlockCount = 12;

struct BlockInfo {
  std::string_view name;  // "W1", "b1", ...
  Eigen::Index rows = 0;
  Eigen::Index cols = 0;
  Eigen::Index offset = 0;  // first index in the flat vector
  Eigen::Index fan_in = 0;  // input width of the layer the block belongs to (for initialisation)
  Eigen::Index size() const { return rows * cols; }
};

class ParamLayout {
 public:
  // n_nodes = N >= 1. n_params = h(2N+1) + h + h^2 + h + 2 (114h + h + h + 1); 9,422 for N = 108.
  explicit ParamLayout(std::int32_t n_nodes);

  std::int32_t n_nodes() const { return n_nodes_; }
  Eigen::Index n_params() const { return n_params_; }
  const BlockInfo& block(Block id) const { return blocks_[static_cast<std::size_t>(id)]; }
  const std::array<BlockInfo, kBlockCount>& blocks() const { return blocks_; }
  // The block with this spec name ("V1"), if any.
  std::optional<Block> find(std::string_view name) const;

 private:
  std::int32_t n_nodes_;
  Eigen::Index n_params_ = 0;
  std::array<BlockInfo, kBlockCount> blocks_{};
};

// Named views of the blocks of one flat vector. S is Scalar (mutable views) or const Scalar.
// Member names are snake_case; `*_bias` are the spec's lower-case vectors (v1 -> v1_bias).
template <class S>
struct ParamViews {
  using Scalar = std::remove_const_t<S>;
  using MatrixX = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  using VectorX = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  using MatrixMap = Eigen::Map<std::conditional_t<std::is_const_v<S>, const MatrixX, MatrixX>>;
  using VectorMap = Eigen::Map<std::conditional_t<std::is_const_v<S>, const VectorX, VectorX>>;

  // data points at n_params values laid out as `layout` says.
  ParamViews(const ParamLayout& layout, S* data)
      : w1(matrix(layout, Block::kW1, data)),
        b1(vector(layout, Block::kB1, data)),
        w2(matrix(layout, Block::kW2, data)),
        b2(vector(layout, Block::kB2, data)),
        v1(matrix(layout, Block::kV1, data)),
        v1_bias(vector(layout, Block::kV1Bias, data)),
        v2(matrix(layout, Block::kV2, data)),
        v2_bias(vector(layout, Block::kV2Bias, data)),
        u1(matrix(layout, Block::kU1, data)),
        u1_bias(vector(layout, Block::kU1Bias, data)),
        u2(matrix(layout, Block::kU2, data)),
        u2_bias(vector(layout, Block::kU2Bias, data)) {}

  MatrixMap w1;       // h x (2N+1): columns 0..N-1 act on X_i, N..2N-1 on X_j, 2N on E_ij
  VectorMap b1;       // h
  MatrixMap w2;       // h x h
  VectorMap b2;       // h
  MatrixMap v1;       // h x 114, column ranges kMsg*
  VectorMap v1_bias;  // h
  MatrixMap v2;       // 1 x h
  VectorMap v2_bias;  // 1
  MatrixMap u1;       // h x 114, column ranges kMsg*
  VectorMap u1_bias;  // h
  MatrixMap u2;       // 1 x h
  VectorMap u2_bias;  // 1

 private:
  static MatrixMap matrix(const ParamLayout& layout, Block id, S* data) {
    const BlockInfo& info = layout.block(id);
    return MatrixMap(data + info.offset, info.rows, info.cols);
  }
  static VectorMap vector(const ParamLayout& layout, Block id, S* data) {
    const BlockInfo& info = layout.block(id);
    return VectorMap(data + info.offset, info.size());
  }
};

// Initial parameters like PyTorch's nn.Linear default: every weight and bias uniform in
// [-1/sqrt(fan_in), 1/sqrt(fan_in)). Drawn in flat-vector order from std::mt19937_64(seed) with a
// hand-rolled uniform (top 53 bits of each draw), so the values are identical with every standard
// library. Returned in double; Gtm<float> rounds them. Size n_params.
Eigen::VectorXd init_params(const ParamLayout& layout, std::uint64_t seed);

}  // namespace streak::model
