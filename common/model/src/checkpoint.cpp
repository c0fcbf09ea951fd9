// SPDX-License-Identifier: Apache-2.0
// The versioned little-endian checkpoint format of checkpoint.hpp: explicit byte encoding (no
// struct dumps), so files are identical on every host, and a bounds-checked reader that names
// the field where a truncated file ends.
#include "streak/model/checkpoint.hpp"

#include <array>
#include <bit>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

namespace streak::model {

namespace {

constexpr std::array<char, 4> kMagic = {'S', 'T', 'R', 'K'};
constexpr std::uint32_t kMaxNameLength = 64;
constexpr std::array<std::string_view, 5> kBlockNames = {"params", "adam_m", "adam_v", "fisher",
                                                         "anchor"};

class Writer {
 public:
  void u32(std::uint32_t value) {
    for (int k = 0; k < 4; ++k) bytes_.push_back(static_cast<char>((value >> (8 * k)) & 0xFFu));
  }
  void u64(std::uint64_t value) {
    for (int k = 0; k < 8; ++k) bytes_.push_back(static_cast<char>((value >> (8 * k)) & 0xFFu));
  }
  void text(std::string_view value) { bytes_.insert(bytes_.end(), value.begin(), value.end()); }
  void block(std::string_view name, const Eigen::VectorXf& values) {
    u32(static_cast<std::uint32_t>(name.size()));
    text(name);
    u64(static_cast<std::uint64_t>(values.size()));
    for (const float value : values) u32(std::bit_cast<std::uint32_t>(value));
  }
  const std::vector<char>& bytes() const { return bytes_; }

 private:
  std::vector<char> bytes_;
};

class Reader {
 public:
  Reader(const std::vector<char>& bytes, const std::filesystem::path& path)
      : bytes_(bytes), path_(path) {}

  Result<std::uint64_t> unsigned_int(std::size_t width, std::string_view field) {
    if (bytes_.size() - position_ < width) return truncated(field);
    std::uint64_t value = 0;
    for (std::size_t k = 0; k < width; ++k) {
      value |= static_cast<std::uint64_t>(static_cast<unsigned char>(bytes_[position_ + k]))
               << (8 * k);
    }
    position_ += width;
    return value;
  }
  Result<std::string> text(std::size_t length, std::string_view field) {
    if (bytes_.size() - position_ < length) return truncated(field);
    std::string value(bytes_.data() + position_, length);
    position_ += length;
    return value;
  }
  Status floats(Eigen::VectorXf& values, std::string_view field) {
    const auto count = static_cast<std::size_t>(values.size());
    if ((bytes_.size() - position_) / 4 < count) return truncated(field);
    for (std::size_t k = 0; k < count; ++k) {
      std::uint32_t word = 0;
      for (std::size_t b = 0; b < 4; ++b) {
        word |= static_cast<std::uint32_t>(static_cast<unsigned char>(bytes_[position_ + b]))
                << (8 * b);
      }
      values[static_cast<Eigen::Index>(k)] = std::bit_cast<float>(word);
      position_ += 4;
    }
    return ok_status();
  }
  std::size_t remaining() const { return bytes_.size() - position_; }

 private:
  Error truncated(std::string_view field) const {
    return make_error(ErrorCode::kParse,
                      "truncated checkpoint {}: file ends at byte {} while reading {}",
                      path_.string(), bytes_.size(), field);
  }

  const std::vector<char>& bytes_;
  const std::filesystem::path& path_;
  std::size_t position_ = 0;
};

Status check_size(const std::filesystem::path& path, std::string_view name, Eigen::Index size,
                  Eigen::Index n_params) {
  if (size == n_params) return ok_status();
  return make_error(ErrorCode::kValidation,
                    "checkpoint {}: size mismatch: block '{}' has {} values, n_params is {}",
                    path.string(), name, size, n_params);
}

Result<std::vector<char>> read_file(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) {
    return make_error(ErrorCode::kIo, "cannot open checkpoint {}: {}", path.string(),
                      std::strerror(errno));
  }
  std::vector<char> bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  if (file.bad()) return make_error(ErrorCode::kIo, "cannot read checkpoint {}", path.string());
  return bytes;
}

// Stores values under name in checkpoint (name is one of kBlockNames).
void store_block(Checkpoint& checkpoint, std::string_view name, Eigen::VectorXf values) {
  if (name == "params") checkpoint.params = std::move(values);
  if (name == "fisher") checkpoint.fisher = std::move(values);
  if (name == "anchor") checkpoint.anchor = std::move(values);
  if (name == "adam_m" || name == "adam_v") {
    if (!checkpoint.adam) checkpoint.adam = AdamState<float>{};
    (name == "adam_m" ? checkpoint.adam->m : checkpoint.adam->v) = std::move(values);
  }
}

}  // namespace

Status save_checkpoint(const std::filesystem::path& path, const Checkpoint& checkpoint) {
  if (checkpoint.n_nodes < 1) {
    return make_error(ErrorCode::kValidation, "checkpoint {}: n_nodes {} < 1", path.string(),
                      checkpoint.n_nodes);
  }
  const Eigen::Index n_params = ParamLayout(checkpoint.n_nodes).n_params();
  std::vector<std::pair<std::string_view, const Eigen::VectorXf*>> blocks = {
      {"params", &checkpoint.params}};
  if (checkpoint.adam) {
    blocks.emplace_back("adam_m", &checkpoint.adam->m);
    blocks.emplace_back("adam_v", &checkpoint.adam->v);
  }
  if (checkpoint.fisher) blocks.emplace_back("fisher", &*checkpoint.fisher);
  if (checkpoint.anchor) blocks.emplace_back("anchor", &*checkpoint.anchor);
  for (const auto& [name, values] : blocks) {
    if (Status status = check_size(path, name, values->size(), n_params); !status) return status;
  }

  Writer writer;
  writer.text(std::string_view(kMagic.data(), kMagic.size()));
  writer.u32(kCheckpointVersion);
  writer.u32(static_cast<std::uint32_t>(checkpoint.n_nodes));
  writer.u32(static_cast<std::uint32_t>(kHidden));
  writer.u64(static_cast<std::uint64_t>(n_params));
  writer.u64(checkpoint.adam ? static_cast<std::uint64_t>(checkpoint.adam->step) : 0);
  writer.u32(static_cast<std::uint32_t>(blocks.size()));
  for (const auto& [name, values] : blocks) writer.block(name, *values);

  std::filesystem::path temporary = path;
  temporary += ".tmp";
  {
    std::ofstream file(temporary, std::ios::binary | std::ios::trunc);
    if (!file) {
      return make_error(ErrorCode::kIo, "cannot create checkpoint {}: {}", temporary.string(),
                        std::strerror(errno));
    }
    file.write(writer.bytes().data(), static_cast<std::streamsize>(writer.bytes().size()));
    file.close();
    if (!file) return make_error(ErrorCode::kIo, "cannot write checkpoint {}", temporary.string());
  }
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) {
    return make_error(ErrorCode::kIo, "cannot rename {} to {}: {}", temporary.string(),
                      path.string(), error.message());
  }
  return ok_status();
}

Result<Checkpoint> load_checkpoint(const std::filesystem::path& path) {
  Result<std::vector<char>> bytes = read_file(path);
  if (!bytes) return bytes.error();
  Reader reader(*bytes, path);

  Result<std::string> magic = reader.text(kMagic.size(), "the magic");
  if (!magic) return magic.error();
  if (*magic != std::string_view(kMagic.data(), kMagic.size())) {
    return make_error(ErrorCode::kParse, "{} is not a STREAK checkpoint (wrong magic)",
                      path.string());
  }
  Result<std::uint64_t> version = reader.unsigned_int(4, "the version");
  if (!version) return version.error();
  if (*version != kCheckpointVersion) {
    return make_error(ErrorCode::kParse, "checkpoint {} has version {}, this build reads {}",
                      path.string(), *version, kCheckpointVersion);
  }
  Result<std::uint64_t> n_nodes = reader.unsigned_int(4, "n_nodes");
  if (!n_nodes) return n_nodes.error();
  Result<std::uint64_t> n_hidden = reader.unsigned_int(4, "n_hidden");
  if (!n_hidden) return n_hidden.error();
  Result<std::uint64_t> n_params = reader.unsigned_int(8, "n_params");
  if (!n_params) return n_params.error();
  Result<std::uint64_t> adam_step = reader.unsigned_int(8, "adam_step");
  if (!adam_step) return adam_step.error();
  Result<std::uint64_t> n_blocks = reader.unsigned_int(4, "n_blocks");
  if (!n_blocks) return n_blocks.error();

  if (*n_nodes < 1 || *n_nodes > 1'000'000) {
    return make_error(ErrorCode::kValidation, "checkpoint {}: n_nodes {} out of range",
                      path.string(), *n_nodes);
  }
  if (*n_hidden != static_cast<std::uint64_t>(kHidden)) {
    return make_error(ErrorCode::kValidation, "checkpoint {}: hidden width {}, the GTM has {}",
                      path.string(), *n_hidden, kHidden);
  }
  Checkpoint checkpoint;
  checkpoint.n_nodes = static_cast<std::int32_t>(*n_nodes);
  const Eigen::Index expected = ParamLayout(checkpoint.n_nodes).n_params();
  if (*n_params != static_cast<std::uint64_t>(expected)) {
    return make_error(ErrorCode::kValidation,
                      "checkpoint {}: size mismatch: n_params {} but N = {}, h = {} give {}",
                      path.string(), *n_params, *n_nodes, kHidden, expected);
  }

  std::vector<std::string> seen;
  for (std::uint64_t b = 0; b < *n_blocks; ++b) {
    Result<std::uint64_t> name_length = reader.unsigned_int(4, "a block name length");
    if (!name_length) return name_length.error();
    if (*name_length < 1 || *name_length > kMaxNameLength) {
      return make_error(ErrorCode::kParse, "checkpoint {}: block {} has a name of length {}",
                        path.string(), b, *name_length);
    }
    Result<std::string> name = reader.text(static_cast<std::size_t>(*name_length), "a block name");
    if (!name) return name.error();
    bool known = false;
    for (const std::string_view candidate : kBlockNames) known = known || candidate == *name;
    if (!known) {
      return make_error(ErrorCode::kParse, "checkpoint {}: unknown block '{}'", path.string(),
                        *name);
    }
    for (const std::string& other : seen) {
      if (other == *name) {
        return make_error(ErrorCode::kParse, "checkpoint {}: block '{}' appears twice",
                          path.string(), *name);
      }
    }
    seen.push_back(*name);
    const std::string field = "the count of block '" + *name + "'";
    Result<std::uint64_t> count = reader.unsigned_int(8, field);
    if (!count) return count.error();
    if (*count != static_cast<std::uint64_t>(expected)) {
      return make_error(ErrorCode::kValidation,
                        "checkpoint {}: size mismatch: block '{}' has {} values, n_params is {}",
                        path.string(), *name, *count, expected);
    }
    Eigen::VectorXf values(expected);
    if (Status status = reader.floats(values, "the values of block '" + *name + "'"); !status) {
      return status.error();
    }
    store_block(checkpoint, *name, std::move(values));
  }
  if (reader.remaining() != 0) {
    return make_error(ErrorCode::kParse, "checkpoint {}: {} unexpected bytes after the last block",
                      path.string(), reader.remaining());
  }
  if (checkpoint.params.size() == 0) {
    return make_error(ErrorCode::kParse, "checkpoint {}: no 'params' block", path.string());
  }
  if (checkpoint.adam && (checkpoint.adam->m.size() == 0 || checkpoint.adam->v.size() == 0)) {
    return make_error(ErrorCode::kParse, "checkpoint {}: 'adam_m' and 'adam_v' must come together",
                      path.string());
  }
  if (checkpoint.adam) checkpoint.adam->step = static_cast<std::int64_t>(*adam_step);
  return checkpoint;
}

Status check_checkpoint_layout(const Checkpoint& checkpoint, const ParamLayout& layout) {
  if (checkpoint.n_nodes != layout.n_nodes() || checkpoint.params.size() != layout.n_params()) {
    return make_error(ErrorCode::kValidation,
                      "checkpoint for N = {} ({} parameters) does not fit a model with N = {} "
                      "({} parameters)",
                      checkpoint.n_nodes, checkpoint.params.size(), layout.n_nodes(),
                      layout.n_params());
  }
  return ok_status();
}

}  // namespace streak::model
