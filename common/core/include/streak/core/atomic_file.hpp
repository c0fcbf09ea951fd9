// SPDX-License-Identifier: Apache-2.0
// write_file_atomically: text through PATH.tmp.PID and a rename, so a crash never leaves a
// half-written file under PATH and concurrent writers (parallel runs) never share a temp file.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "streak/core/result.hpp"

namespace streak {

inline Status write_file_atomically(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::path tmp = path;
  tmp += fmt::format(".tmp.{}", static_cast<long>(::getpid()));
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) return make_error(ErrorCode::kIo, "{}: cannot open for writing", tmp.string());
    out << text;
    out.flush();
    if (!out) return make_error(ErrorCode::kIo, "{}: write failed", tmp.string());
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) return make_error(ErrorCode::kIo, "{}: rename failed: {}", path.string(), ec.message());
  return ok_status();
}

}  // namespace streak
