// SPDX-License-Identifier: Apache-2.0
// The whole-file gzip reader. zlib is not instrumented, so coverage alone would not steer the
// fuzzer into it; the input is therefore also used as a payload the target gzips itself: read
// back it must come out byte for byte, and cut anywhere after the magic it must be an error,
// never a shorter text. Any bytes as they are must give the text or an I/O error naming the file.
#include <cstdint>
#include <string>
#include <vector>

#include <fuzzer/FuzzedDataProvider.h>
#include <zlib.h>

#include "detail/gz_file.hpp"
#include "fuzz_support.hpp"

namespace streak::fuzz {
namespace {

std::vector<std::uint8_t> gzip(const std::vector<std::uint8_t>& payload, int level) {
  z_stream stream{};
  check(deflateInit2(&stream, level, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY) == Z_OK,
        "deflateInit2");
  std::vector<std::uint8_t> out(deflateBound(&stream, static_cast<uLong>(payload.size())));
  stream.next_in = const_cast<Bytef*>(payload.data());
  stream.avail_in = static_cast<uInt>(payload.size());
  stream.next_out = out.data();
  stream.avail_out = static_cast<uInt>(out.size());
  check(deflate(&stream, Z_FINISH) == Z_STREAM_END, "deflate");
  out.resize(stream.total_out);
  deflateEnd(&stream);
  return out;
}

}  // namespace
}  // namespace streak::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace streak;
  static const fuzz::InputFile file(".gz");
  FuzzedDataProvider in(data, size);
  const int mode = in.ConsumeIntegralInRange<int>(0, 2);
  const int level = in.ConsumeIntegralInRange<int>(0, 9);
  const auto cut_at = in.ConsumeIntegral<std::uint32_t>();
  const std::vector<std::uint8_t> payload = in.ConsumeRemainingBytes<std::uint8_t>();

  if (mode == 0) {  // the bytes as they are
    const auto& path = file.write(payload.data(), payload.size());
    auto text = scene::detail::read_gz_file(path);
    if (!text) {
      fuzz::check(text.error().code == ErrorCode::kIo, "a gzip error is kIo");
      fuzz::check(fuzz::names(text.error().message, path.string()), "an error names the file");
      return 0;
    }
    fuzz::check(text->size() <= scene::kMaxInputBytes, "decompressed size within the limit");
    return 0;
  }
  const std::vector<std::uint8_t> compressed = fuzz::gzip(payload, level);
  if (mode == 1) {  // whole: the payload again
    auto text = scene::detail::read_gz_file(file.write(compressed.data(), compressed.size()));
    fuzz::check(text.ok(), "a gzip file reads");
    fuzz::check(std::string(payload.begin(), payload.end()) == *text, "the payload comes back");
    return 0;
  }
  // Cut after the two magic bytes (before them zlib reads a file as plain text) and before the
  // end of the 8-byte trailer.
  const std::size_t cut = 2 + cut_at % (compressed.size() - 2);
  const auto& path = file.write(compressed.data(), cut);
  auto text = scene::detail::read_gz_file(path);
  fuzz::check(!text.ok(), "a cut gzip file is an error");
  fuzz::check(fuzz::names(text.error().message, path.string()), "the error names the file");
  return 0;
}
