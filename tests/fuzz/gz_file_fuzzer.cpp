// SPDX-License-Identifier: Apache-2.0
// The whole-file gzip reader on any bytes as a file: corrupt, truncated, concatenated or plain
// input must give the text or an I/O error naming the file, within the decompressed-size limit.
#include <cstdint>

#include "detail/gz_file.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace streak;
  static const fuzz::InputFile file(".gz");
  const auto& path = file.write(data, size);
  auto text = scene::detail::read_gz_file(path);
  if (!text) {
    fuzz::check(text.error().code == ErrorCode::kIo, "a gzip error is kIo");
    fuzz::check(fuzz::names(text.error().message, path.string()), "an error names the file");
    return 0;
  }
  fuzz::check(text->size() <= scene::kMaxInputBytes, "decompressed size within the limit");
  return 0;
}
