// SPDX-License-Identifier: Apache-2.0
// Whole-file reading through zlib: gzopen/gzread read .gz files and, transparently, plain ones.
#pragma once

#include <filesystem>
#include <string>

#include "streak/core/result.hpp"

namespace streak::scene::detail {

// The decompressed content of path; kIo if it cannot be opened, is not a regular file, is corrupt
// or cut short, or decompresses to more than kMaxInputBytes (checked as it grows, so a bomb costs
// no more).
Result<std::string> read_gz_file(const std::filesystem::path& path);

}  // namespace streak::scene::detail
