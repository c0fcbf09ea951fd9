// SPDX-License-Identifier: Apache-2.0
// zlib-based whole-file reading (see detail/gz_file.hpp).
#include "detail/gz_file.hpp"

#include <algorithm>
#include <memory>

#include <zlib.h>

#include "detail/input_file.hpp"
#include "streak/scene/limits.hpp"

namespace streak::scene::detail {

Result<std::string> read_gz_file(const std::filesystem::path& path) {
  if (Status readable = check_input_file(path); !readable) return readable.error();
  const std::unique_ptr<gzFile_s, decltype(&gzclose)> file(gzopen(path.c_str(), "rb"), &gzclose);
  if (!file) return make_error(ErrorCode::kIo, "{}: cannot open file", path.string());
  // zlib's input buffer (128 KiB, its output buffer twice that) need not outgrow the file.
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  gzbuffer(file.get(), static_cast<unsigned>(std::clamp<std::uintmax_t>(size, 8192, 1U << 17U)));
  std::string text;
  // The buffer is zero-filled as it grows: 16 KiB first, so a small file (classes.json, a fuzz
  // input) does not cost a fresh megabyte (that made fuzzing 3 times slower), then 1 MiB reads.
  constexpr unsigned kLargeChunk = 1U << 20U;
  unsigned chunk = 1U << 14U;
  while (true) {
    const std::size_t old_size = text.size();
    text.resize(old_size + chunk);
    const int n = gzread(file.get(), text.data() + old_size, chunk);
    // A cut gzip stream ends with 0, not -1: "unexpected end of file" is only in gzerror (it
    // read as the shorter text, or whole when only the CRC trailer was cut: fuzz_gz_file).
    int code = Z_OK;
    const char* message = gzerror(file.get(), &code);
    if (n < 0 || code != Z_OK) {
      return make_error(ErrorCode::kIo, "{}: read error: {}", path.string(), message);
    }
    text.resize(old_size + static_cast<std::size_t>(n));
    if (n == 0) break;
    if (static_cast<unsigned>(n) == chunk) chunk = kLargeChunk;
    if (text.size() > kMaxInputBytes) {
      return make_error(ErrorCode::kIo, "{}: decompresses to more than {} bytes (a gzip bomb?)",
                        path.string(), kMaxInputBytes);
    }
  }
  return text;
}

}  // namespace streak::scene::detail
