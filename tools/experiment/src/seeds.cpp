// SPDX-License-Identifier: Apache-2.0
// The multi-seed layout (see seeds.hpp).
#include "seeds.hpp"

#include <algorithm>
#include <charconv>
#include <set>
#include <system_error>
#include <utility>

#include <fmt/format.h>

namespace streak::experiment {

namespace fs = std::filesystem;

std::vector<SeedRun> seed_runs(const RunOptions& options) {
  if (options.seeds.empty()) return {{options.seed, options.out_dir}};
  std::vector<SeedRun> runs;
  for (const std::uint64_t seed : options.seeds) {
    runs.push_back({seed, options.out_dir / seed_dir_name(seed)});
  }
  return runs;
}

Status validate_seeds(const std::vector<std::uint64_t>& seeds) {
  std::set<std::uint64_t> seen;
  for (const std::uint64_t seed : seeds) {
    if (!seen.insert(seed).second) {
      return make_error(ErrorCode::kConfig, "--seeds: seed {} is given twice", seed);
    }
  }
  return ok_status();
}

std::string seed_dir_name(std::uint64_t seed) { return fmt::format("seed_{}", seed); }

std::vector<std::string> seed_dir_names(const fs::path& out_dir) {
  std::vector<std::pair<std::uint64_t, std::string>> found;
  std::error_code ec;
  for (const fs::directory_entry& entry : fs::directory_iterator(out_dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (!entry.is_directory() || !name.starts_with("seed_")) continue;
    const std::string_view digits = std::string_view(name).substr(5);
    std::uint64_t seed = 0;
    const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), seed);
    if (digits.empty() || error != std::errc() || end != digits.data() + digits.size()) continue;
    found.emplace_back(seed, name);
  }
  std::sort(found.begin(), found.end());
  std::vector<std::string> names;
  for (auto& [seed, name] : found) names.push_back(std::move(name));
  return names;
}

}  // namespace streak::experiment
