// SPDX-License-Identifier: Apache-2.0
// How STREAK's replay samples M_{k-1} enter a session's training (algorithm.md section 4; the
// paper says neither): where they go in the order, and how much each one's loss counts.
//
// Placement (batch size 1, so the order is the whole schedule):
//   kInterleaved (paper reading, default): replay spread evenly through D_k in stream order, the
//     same order every epoch (training_order.hpp).
//   kBlock: D_k in stream order, then M_{k-1} in key order, every epoch (each epoch ends on the
//     old households).
//   kShuffled: the union D_k + M_{k-1}, a new permutation every epoch (seeded like joint's).
//
// Weighting (a per-sample factor on L_model, and so on its gradient; the penalty is not
// scaled):
//   kNone (paper reading, default): every sample weighs 1.
//   kBuffer: D_k weighs 1, a replay sample its buffer weight (1 / (beta (k - j + 1)) by eq. 7).
//   kBalanced (ER-GNN): L = b L_new + (1 - b) L_replay with b = m / (n + m) and each L the mean
//     over its n new or m replay samples, scaled by n + m so an epoch's weights still sum to its
//     n + m steps: a new sample weighs m / n, a replay sample n / m.
//   kFrequency: the buffer weights as how often a sample is replayed, not how much its loss
//     counts. Every epoch draws m replay steps from M_{k-1} by systematic resampling with
//     probability w_s / sum w (one seeded offset per epoch), so a sample is replayed
//     floor(m w_s / sum w) or that plus one times, m w_s / sum w on average; every step weighs 1.
//     The epoch keeps its m replay steps: the weights move replay between the sessions (the
//     newest most), they do not shrink it.
//
// Distillation (beyond the paper; DER++/LwF-style, Buzzega et al. 2020, Li & Hoiem 2016): with
// distill = alpha > 0, a replay step also pulls the model's distributions toward those of
// theta^{k-1} (the model that finished the previous session) on the same input: the step's loss
// is L_model + alpha mean_i CE(p_i^{k-1}, p_i). The teacher is the previous model rather than
// logits stored with each sample, so nothing extra crosses the wire or sits in SQLite; its output
// is recomputed per step (one more forward pass on replay steps).
#pragma once

#include <cstdint>
#include <string_view>

#include "streak/core/result.hpp"

namespace streak::learn {

enum class ReplayPlacement : std::uint8_t { kInterleaved = 0, kBlock = 1, kShuffled = 2 };
enum class ReplayWeighting : std::uint8_t { kNone = 0, kBuffer = 1, kBalanced = 2, kFrequency = 3 };

const char* replay_placement_name(ReplayPlacement placement);  // "interleaved", "block", "shuffled"
Result<ReplayPlacement> parse_replay_placement(std::string_view text);
// "none", "buffer", "balanced", "frequency"
const char* replay_weighting_name(ReplayWeighting weighting);
Result<ReplayWeighting> parse_replay_weighting(std::string_view text);

struct ReplayConfig {
  ReplayPlacement placement = ReplayPlacement::kInterleaved;
  ReplayWeighting weighting = ReplayWeighting::kNone;
  double distill = 0.0;  // alpha >= 0; 0 (paper) = no distillation
};

}  // namespace streak::learn
