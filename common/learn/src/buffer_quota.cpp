// SPDX-License-Identifier: Apache-2.0
// Per-session buffer quotas of the paper's formula and of the geometric rule (see
// buffer_quota.hpp for both rules and the Table V check).
#include "streak/learn/buffer_quota.hpp"

#include <cmath>

#include "streak/core/check.hpp"
#include "streak/core/enum_names.hpp"

namespace streak::learn {

const char* buffer_rule_name(BufferRule rule) {
  switch (rule) {
    case BufferRule::kPaper: return "paper";
    case BufferRule::kGeometric: return "geometric";
  }
  return "?";
}

Result<BufferRule> parse_buffer_rule(std::string_view text) {
  return parse_enum(text, std::array{BufferRule::kPaper, BufferRule::kGeometric}, buffer_rule_name,
                    "buffer rule");
}

Status validate_buffer_config(const BufferConfig& config) {
  if (!std::isfinite(config.beta) || config.beta < 1.0) {
    return make_error(ErrorCode::kConfig, "beta must be finite and >= 1, got {}", config.beta);
  }
  if (!(config.geometric_keep > 0.0 && config.geometric_keep < 1.0)) {
    return make_error(ErrorCode::kConfig, "the geometric keep fraction must be in (0, 1), got {}",
                      config.geometric_keep);
  }
  return ok_status();
}

std::int64_t buffer_quota(const BufferConfig& config, std::int64_t n_source, std::int32_t age) {
  STREAK_CHECK(n_source >= 0 && age >= 1, "buffer_quota: n_source >= 0 and age >= 1");
  const auto n = static_cast<double>(n_source);
  if (config.rule == BufferRule::kPaper) {
    // floor(|D| / (beta a)); the division in double is exact enough for any |D| < 2^52.
    return static_cast<std::int64_t>(std::floor(n / (config.beta * age)));
  }
  // Geometric: ceil(|D| / beta) for the newest, then floor(keep n) once per session of age. The
  // quota is applied to the integer kept count, as the buffer shrinks session by session.
  auto quota = static_cast<std::int64_t>(std::ceil(n / config.beta));
  for (std::int32_t a = 1; a < age; ++a) {
    quota =
        static_cast<std::int64_t>(std::floor(config.geometric_keep * static_cast<double>(quota)));
  }
  return quota;
}

std::uint64_t selection_seed(std::uint64_t run_seed, std::int32_t rebuild_session,
                             std::int32_t source_session) {
  // SplitMix64-style mixing of the three numbers.
  std::uint64_t x = run_seed;
  for (const std::int32_t v : {rebuild_session, source_session}) {
    x = (x ^ static_cast<std::uint64_t>(static_cast<std::uint32_t>(v))) * 0x9e3779b97f4a7c15ULL;
    x ^= x >> 31;
  }
  return x;
}

double buffer_weight(const BufferConfig& config, std::int32_t age) {
  STREAK_CHECK(age >= 1, "buffer_weight: age >= 1");
  if (config.rule == BufferRule::kPaper) return 1.0 / (config.beta * age);
  return std::pow(config.geometric_keep, age - 1) / config.beta;
}

std::vector<std::int64_t> buffer_sizes(const BufferConfig& config,
                                       std::span<const std::int64_t> session_sizes) {
  std::vector<std::int64_t> sizes;
  for (std::size_t k = 0; k < session_sizes.size(); ++k) {
    std::int64_t total = 0;
    for (std::size_t j = 0; j <= k; ++j) {
      total += buffer_quota(config, session_sizes[j], static_cast<std::int32_t>(k - j + 1));
    }
    sizes.push_back(total);
  }
  return sizes;
}

std::vector<std::int64_t> streak_training_sizes(const BufferConfig& config,
                                                std::span<const std::int64_t> session_sizes) {
  const std::vector<std::int64_t> memory = buffer_sizes(config, session_sizes);
  std::vector<std::int64_t> sizes;
  for (std::size_t k = 0; k < session_sizes.size(); ++k) {
    sizes.push_back(session_sizes[k] + (k == 0 ? 0 : memory[k - 1]));
  }
  return sizes;
}

std::vector<std::int64_t> joint_training_sizes(std::span<const std::int64_t> session_sizes) {
  std::vector<std::int64_t> sizes;
  std::int64_t total = 0;
  for (const std::int64_t n : session_sizes) sizes.push_back(total += n);
  return sizes;
}

}  // namespace streak::learn
