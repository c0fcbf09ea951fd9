// SPDX-License-Identifier: Apache-2.0
// Whole-file reading through zlib: gzopen/gzread read .gz files and, transparently, plain ones.
#pragma once

#include <filesystem>
#include <string>

#include "streak/core/result.hpp"

namespace streak::scene::detail {

// The decompressed content of path; kIo if it cannot be opened or is corrupt.
Result<std::string> read_gz_file(const std::filesystem::path& path);

}  // namespace streak::scene::detail
