// SPDX-License-Identifier: Apache-2.0
// Offsets of the GTM's parameter blocks in the flat vector, and their PyTorch-style initial values.
#include "streak/model/param_layout.hpp"

#include <cmath>
#include <random>

#include "streak/core/check.hpp"

namespace streak::model {

ParamLayout::ParamLayout(std::int32_t n_nodes) : n_nodes_(n_nodes) {
  STREAK_CHECK(n_nodes >= 1, "a GTM needs at least one node");
  const Eigen::Index h = kHidden;
  const Eigen::Index in1 = 2 * static_cast<Eigen::Index>(n_nodes) + 1;  // [X_i ; X_j ; E_ij]
  const Eigen::Index msg = kMessage;
  // {name, rows, cols, fan_in} in storage order; offsets are accumulated below.
  const std::array<BlockInfo, kBlockCount> shapes = {{
      {"W1", h, in1, 0, in1},
      {"b1", h, 1, 0, in1},
      {"W2", h, h, 0, h},
      {"b2", h, 1, 0, h},
      {"V1", h, msg, 0, msg},
      {"v1", h, 1, 0, msg},
      {"V2", 1, h, 0, h},
      {"v2", 1, 1, 0, h},
      {"U1", h, msg, 0, msg},
      {"u1", h, 1, 0, msg},
      {"U2", 1, h, 0, h},
      {"u2", 1, 1, 0, h},
  }};
  Eigen::Index offset = 0;
  for (std::size_t k = 0; k < kBlockCount; ++k) {
    blocks_[k] = shapes[k];
    blocks_[k].offset = offset;
    offset += shapes[k].size();
  }
  n_params_ = offset;
}

std::optional<Block> ParamLayout::find(std::string_view name) const {
  for (std::size_t k = 0; k < kBlockCount; ++k) {
    if (blocks_[k].name == name) return static_cast<Block>(k);
  }
  return std::nullopt;
}

namespace {

// Uniform in [0, 1) from the top 53 bits of one 64-bit draw: exact and library-independent
// (std::uniform_real_distribution is not specified bit for bit).
double uniform01(std::mt19937_64& engine) {
  return static_cast<double>(engine() >> 11) * 0x1.0p-53;
}

}  // namespace

Eigen::VectorXd init_params(const ParamLayout& layout, std::uint64_t seed) {
  std::mt19937_64 engine(seed);
  Eigen::VectorXd params(layout.n_params());
  for (const BlockInfo& info : layout.blocks()) {
    const double bound = 1.0 / std::sqrt(static_cast<double>(info.fan_in));
    for (Eigen::Index k = 0; k < info.size(); ++k) {
      params[info.offset + k] = bound * (2.0 * uniform01(engine) - 1.0);
    }
  }
  return params;
}

}  // namespace streak::model
