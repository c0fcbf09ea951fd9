// SPDX-License-Identifier: Apache-2.0
// How many samples of each past session the memory buffer keeps (paper eq. 7, algorithm.md
// section 4). After session k the buffer M_k keeps, from every session j <= k (D_k included: it
// is curated at the end of its own session), n_j samples of D_j; session k+1 then trains on
// D_{k+1} plus M_k. The quota depends only on |D_j| and the age a = k - j + 1 >= 1:
//
//   kPaper     (default, the paper's formula): n_j = floor(|D_j| / (beta a)),
//              weight 1 / (beta a). Fractions 1/10, 1/20, 1/30 ...: harmonic, |M_k| grows ~ log k.
//   kGeometric (what the paper's Table V fits): the newest session keeps ceil(|D_j| / beta), each
//              older session keeps floor(keep n) of its previous quota n (keep = 2/3), weight
//              (1 / beta) keep^(a-1). Bounded: |M_k| -> |D| / (beta (1 - keep)) = 3 |D| / beta.
//
// The geometric rule in integers reproduces Table V exactly for |D_j| = 5175 and beta = 10: the
// newest session keeps ceil(517.5) = 518 (floor would give 517 and miss by one), then
// 518 -> 345 -> 230 -> 153, so |M_0..M_3| = 518, 863, 1093, 1246 and the training sets of
// LS_0..LS_4 are 5175 + |M_{k-1}| = 5175, 5693, 6038, 6268, 6421. The paper's formula gives 5175,
// 5692, 5950, 6122, 6251 (|M_k| = 517, 775, 947, 1076). The paper does not say how weights enter
// training: they are recorded with the kept samples and, with ReplayWeighting::kBuffer
// (replay.hpp), scale the replay samples' loss.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "streak/core/result.hpp"
#include "streak/learn/selection.hpp"

namespace streak::learn {

enum class BufferRule : std::uint8_t {
  kPaper = 0,      // floor(|D| / (beta a))
  kGeometric = 1,  // ceil(|D| / beta), then floor(keep n) per session of age
};

const char* buffer_rule_name(BufferRule rule);  // "paper", "geometric"
Result<BufferRule> parse_buffer_rule(std::string_view text);

struct BufferConfig {
  BufferRule rule = BufferRule::kPaper;
  double beta = 10.0;                 // the paper's best of 5, 10, 15
  double geometric_keep = 2.0 / 3.0;  // kGeometric: fraction of an older session's quota kept
  SelectionRule selection = SelectionRule::kMeanFeature;  // which samples fill the quota
};

// kConfig unless beta >= 1 and finite, 0 < geometric_keep < 1.
Status validate_buffer_config(const BufferConfig& config);

// n_j: samples kept from a session of n_source samples at age a = k - j + 1 >= 1.
std::int64_t buffer_quota(const BufferConfig& config, std::int64_t n_source, std::int32_t age);
// The kRandom generator's seed for session source_session at the rebuild after rebuild_session
// of a run with seed run_seed: a different draw per rebuild and session, the same in the buffer
// service and offline.
std::uint64_t selection_seed(std::uint64_t run_seed, std::int32_t rebuild_session,
                             std::int32_t source_session);
// The weight a kept sample carries: 1 / (beta a) (paper) or keep^(a-1) / beta (geometric).
double buffer_weight(const BufferConfig& config, std::int32_t age);

// |M_k| for k = 0..K-1 from the session sizes |D_0..D_{K-1}| (sum of quotas of j <= k).
std::vector<std::int64_t> buffer_sizes(const BufferConfig& config,
                                       std::span<const std::int64_t> session_sizes);
// Training samples of STREAK's LS_k: |D_k| + |M_{k-1}| (|D_0| for k = 0); Table V's row.
std::vector<std::int64_t> streak_training_sizes(const BufferConfig& config,
                                                std::span<const std::int64_t> session_sizes);
// Training samples of the joint strategy's LS_k: |D_0| + ... + |D_k|.
std::vector<std::int64_t> joint_training_sizes(std::span<const std::int64_t> session_sizes);

}  // namespace streak::learn
