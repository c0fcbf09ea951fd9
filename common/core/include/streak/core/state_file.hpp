// SPDX-License-Identifier: Apache-2.0
// A service's persisted state (--state FILE): one JSON object tagged with a format name and
// version, replaced atomically (write_file_atomically), so a SIGKILL leaves the old or the new
// state, never half of one. A missing file is a fresh start; anything else that is not this
// format is an error naming the file, and the file is left as it is.
#pragma once

#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "streak/core/atomic_file.hpp"

namespace streak {

inline Status save_state_file(const std::filesystem::path& path, const std::string& format,
                              int version, nlohmann::json body) {
  body["format"] = format;
  body["version"] = version;
  return write_file_atomically(path, body.dump() + "\n");
}

// nullopt if the file does not exist.
inline Result<std::optional<nlohmann::json>> load_state_file(const std::filesystem::path& path,
                                                             const std::string& format,
                                                             int version) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return std::optional<nlohmann::json>();
  if (!std::filesystem::is_regular_file(path, ec)) {
    return make_error(ErrorCode::kIo, "{}: not a regular file", path.string());
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) return make_error(ErrorCode::kIo, "{}: cannot open", path.string());
  std::stringstream text;
  text << in.rdbuf();
  nlohmann::json doc = nlohmann::json::parse(text.str(), nullptr, /*allow_exceptions=*/false);
  if (doc.is_discarded() || !doc.is_object()) {
    return make_error(ErrorCode::kParse, "{}: not a JSON object (a damaged state file?)",
                      path.string());
  }
  if (doc.value("format", "") != format || doc.value("version", -1) != version) {
    return make_error(ErrorCode::kParse,
                      "{}: not a {} state file of version {} (give --state a file of its own)",
                      path.string(), format, version);
  }
  return std::optional<nlohmann::json>(std::move(doc));
}

}  // namespace streak
