// SPDX-License-Identifier: Apache-2.0
// The input-file check (see detail/input_file.hpp).
#include "detail/input_file.hpp"

#include "streak/scene/limits.hpp"

namespace streak::scene::detail {

Status check_input_file(const std::filesystem::path& path) {
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(status)) {
    return make_error(ErrorCode::kIo, "{}: cannot open file (no such file)", path.string());
  }
  if (!std::filesystem::is_regular_file(status)) {
    return make_error(ErrorCode::kIo, "{}: not a regular file (a FIFO, device or directory)",
                      path.string());
  }
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) return make_error(ErrorCode::kIo, "{}: cannot stat: {}", path.string(), ec.message());
  if (size > kMaxInputBytes) {
    return make_error(ErrorCode::kIo, "{}: {} bytes, more than the {} an input file may have",
                      path.string(), size, kMaxInputBytes);
  }
  return ok_status();
}

}  // namespace streak::scene::detail
