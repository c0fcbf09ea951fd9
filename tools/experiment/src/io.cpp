// SPDX-License-Identifier: Apache-2.0
// JSON files, durations and thread counts (see io.hpp).
#include "io.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <thread>

#include <fmt/format.h>

namespace streak::experiment {

Status write_json(const std::filesystem::path& path, const nlohmann::json& doc) {
  return write_file_atomically(path, doc.dump(1) + "\n");
}

Result<nlohmann::json> read_json(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return make_error(ErrorCode::kIo, "{}: cannot open", path.string());
  std::stringstream buffer;
  buffer << in.rdbuf();
  nlohmann::json doc = nlohmann::json::parse(buffer.str(), nullptr, /*allow_exceptions=*/false);
  if (doc.is_discarded()) return make_error(ErrorCode::kParse, "{}: not valid JSON", path.string());
  return doc;
}

std::string format_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const auto total = static_cast<long long>(std::llround(seconds));
  const long long h = total / 3600;
  const long long m = (total % 3600) / 60;
  const long long s = total % 60;
  if (h > 0) return fmt::format("{}h{:02}m", h, m);
  if (m > 0) return fmt::format("{}m{:02}s", m, s);
  return fmt::format("{}s", s);
}

Status validate_threads(std::int32_t requested) {
  if (requested >= 0) return ok_status();
  return make_error(ErrorCode::kConfig, "--threads must be >= 0 (0: one per core), got {}",
                    requested);
}

Status validate_rule_options(const eval::DecisionRule& rule, const std::vector<double>& sweep) {
  if (Status status = eval::validate_rule(rule); !status) return status;
  for (const double ratio : sweep) {
    if (Status status = eval::validate_rule({ratio, rule.threshold}); !status) {
      return make_error(ErrorCode::kConfig, "--sweep-ratios: {}", status.error().message);
    }
  }
  return ok_status();
}

std::int32_t evaluation_threads(std::int32_t requested) {
  if (requested > 0) return requested;
  return static_cast<std::int32_t>(std::max(1u, std::thread::hardware_concurrency()));
}

}  // namespace streak::experiment
