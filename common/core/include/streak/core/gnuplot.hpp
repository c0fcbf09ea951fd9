// SPDX-License-Identifier: Apache-2.0
// render_gnuplot: figures as PNG through gnuplot, a subprocess on a generated script. The data
// files and the script are written first, so without gnuplot (or when it fails) they are still
// there to plot by hand, and the caller goes on with a warning instead of an error.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <span>
#include <string>
#include <utility>

#include <spdlog/spdlog.h>

#include "streak/core/atomic_file.hpp"

namespace streak {

// A file to write: its name in the directory and its text.
using NamedText = std::pair<std::string, std::string>;

// Writes `files` into dir (created), the script among them, then runs `gnuplot script` in dir
// (its output in gnuplot.log). False, after a warning naming the reason, if a file cannot be
// written, gnuplot is not installed or it fails.
inline bool render_gnuplot(const std::filesystem::path& dir, std::span<const NamedText> files,
                           const std::string& script) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  for (const auto& [name, text] : files) {
    if (Status status = write_file_atomically(dir / name, text); !status) {
      spdlog::warn("plots skipped: {}", status.error().message);
      return false;
    }
  }
  if (std::system("command -v gnuplot > /dev/null 2>&1") != 0) {
    spdlog::warn("gnuplot not found: plots skipped (data and script are in {})", dir.string());
    return false;
  }
  const std::string command =
      fmt::format("cd '{}' && gnuplot '{}' > gnuplot.log 2>&1", dir.string(), script);
  if (std::system(command.c_str()) != 0) {
    spdlog::warn("gnuplot failed: see {}", (dir / "gnuplot.log").string());
    return false;
  }
  return true;
}

}  // namespace streak
