// SPDX-License-Identifier: Apache-2.0
// Save and load a GTM's state: parameters, optionally the Adam state, the Fisher diagonal and the
// EWC anchor (the previous session's parameters). Binary format, version 1, all little-endian:
//
//   offset  type          field
//   0       char[4]       magic "STRK"
//   4       uint32        version (1)
//   8       uint32        n_nodes N (>= 1)
//   12      uint32        n_hidden h (must be 20)
//   16      uint64        n_params (must equal ParamLayout(N).n_params())
//   24      uint64        adam_step (0 when there is no Adam state)
//   32      uint32        n_blocks
//   36      blocks, each: uint32 name_length (1..64), char[name_length] name (ASCII, no NUL),
//                         uint64 count (must equal n_params), float32[count] values
//
// Block names: "params" (required), "adam_m" and "adam_v" (both or neither), "fisher",
// "anchor"; each at most once, in any order. Nothing may follow the last block. Values are
// stored as float32 whatever the Scalar of the model that produced them.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>

#include <Eigen/Core>

#include "streak/core/result.hpp"
#include "streak/model/adam.hpp"
#include "streak/model/param_layout.hpp"

namespace streak::model {

inline constexpr std::uint32_t kCheckpointVersion = 1;

struct Checkpoint {
  std::int32_t n_nodes = 0;               // N
  Eigen::VectorXf params;                 // n_params
  std::optional<AdamState<float>> adam;   // m, v: n_params each
  std::optional<Eigen::VectorXf> fisher;  // n_params, diagonal empirical Fisher
  std::optional<Eigen::VectorXf> anchor;  // n_params, theta^{k-1}
};

// Writes checkpoint to path (through path + ".tmp" and a rename, so a crash never leaves a
// half-written file under path). Errors: kValidation if a vector's size is not
// ParamLayout(n_nodes).n_params(); kIo if the file cannot be written.
Status save_checkpoint(const std::filesystem::path& path, const Checkpoint& checkpoint);

// Reads a checkpoint written by save_checkpoint. Errors (each message names the path): kIo if the
// file cannot be read; kParse for a wrong magic, an unsupported version, a truncated file (names
// the field being read), an unknown, duplicate or missing block, trailing bytes; kValidation for
// h != 20 or a size mismatch (n_params against N, a block's count against n_params).
Result<Checkpoint> load_checkpoint(const std::filesystem::path& path);

// kValidation unless checkpoint was written for this layout (same N and n_params).
Status check_checkpoint_layout(const Checkpoint& checkpoint, const ParamLayout& layout);

}  // namespace streak::model
