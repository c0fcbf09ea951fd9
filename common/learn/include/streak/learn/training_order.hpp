// SPDX-License-Identifier: Apache-2.0
// The order in which a learning session presents its samples (batch size 1, so the order is the
// whole schedule), built deterministically from the session's inputs so the DDS trainer service
// and the offline experiment produce the same weights bit for bit (algorithm.md sections 3-4):
//
//   finetuned: D_k in stream order, every epoch.
//   streak:    D_k and the replay samples M_{k-1} (sorted by key: oldest session first, stream
//              order within a session) placed by ReplayConfig::placement (replay.hpp). The
//              default interleaves evenly: with n new and m replay samples, replay sample r
//              (0-based) goes right after the first floor((r + 1) n / (m + 1)) new samples
//              (several replay samples at one position keep their order), the same order every
//              epoch, no randomness. Each item's weight is its loss factor by
//              ReplayConfig::weighting (1 for every sample of the other strategies). With
//              ReplayWeighting::kFrequency the replay steps are drawn anew every epoch
//              (replay.hpp) from a generator seeded with `seed` at the start of the session, then
//              placed as above (kShuffled: the union shuffled by the same generator).
//   joint:     D_0 .. D_k sorted by key, then shuffled by a hand-rolled Fisher-Yates over
//              std::mt19937_64 seeded with `seed` at the start of every session (uniform_below:
//              rejection sampling, so identical with every standard library). By default a new
//              shuffle every epoch from that one generator (what a shuffling data loader does);
//              JointShuffle::kOnce shuffles once and repeats it.
#pragma once

#include <cstdint>
#include <random>
#include <span>
#include <string_view>
#include <utility>
#include <vector>

#include "streak/core/result.hpp"
#include "streak/learn/replay.hpp"
#include "streak/learn/seed.hpp"
#include "streak/learn/session_sample.hpp"

namespace streak::learn {

enum class Strategy : std::uint8_t {
  kFinetuned = 0,  // lower bound: D_k from theta^{k-1}
  kJoint = 1,      // upper bound ("complete"): D_0..D_k shuffled, from scratch every session
  kStreak = 2,     // D_k + M_{k-1} from theta^{k-1} with the consolidation penalty
};

const char* strategy_name(Strategy strategy);            // "finetuned", "joint", "streak"
Result<Strategy> parse_strategy(std::string_view text);  // also accepts "complete" for joint

enum class JointShuffle : std::uint8_t {
  kEachEpoch = 0,  // a new permutation every epoch (default)
  kOnce = 1,       // one permutation per session, repeated every epoch
};

const char* joint_shuffle_name(JointShuffle shuffle);  // "epoch", "once"
Result<JointShuffle> parse_joint_shuffle(std::string_view text);

// Uniform integer in [0, bound) from rng by rejection (no modulo bias); bound >= 1.
std::uint64_t uniform_below(std::mt19937_64& rng, std::uint64_t bound);
// Fisher-Yates: for i = n-1 .. 1, swap items[i] with items[uniform_below(rng, i + 1)]. The one
// shuffle of the learning code (training orders, random buffer selection): ours, not
// std::shuffle, whose draws the standard leaves to the library.
template <class T>
void shuffle_in_place(std::vector<T>& items, std::mt19937_64& rng) {
  for (std::size_t i = items.size(); i > 1; --i) {
    std::swap(items[i - 1], items[static_cast<std::size_t>(uniform_below(rng, i))]);
  }
}
// stream with replay interleaved evenly (rule above); sizes n + m.
std::vector<SessionSample> interleave_evenly(std::span<const SessionSample> stream,
                                             std::span<const SessionSample> replay);
// replay.size() draws from replay by systematic resampling on the weights (one offset from rng),
// in replay's order, each with weight 1; a sample of weight w is drawn floor(m w / sum w) or
// that plus one times. The weights must be >= 0 with a positive sum.
std::vector<SessionSample> draw_by_weight(std::span<const SessionSample> replay,
                                          std::mt19937_64& rng);

class TrainingOrder {
 public:
  // The same order every epoch.
  static TrainingOrder fixed(std::vector<SessionSample> samples);
  // Permutations of samples from a generator seeded with seed here (see the file comment).
  static TrainingOrder shuffled(std::vector<SessionSample> samples, std::uint64_t seed,
                                JointShuffle shuffle);
  // fresh (D_k, stream order) every epoch with m = replay.size() replay steps drawn by the
  // replay samples' weights (ReplayWeighting::kFrequency), placed by placement. samples() is
  // fresh and replay interleaved evenly, each once.
  static TrainingOrder replay_by_frequency(std::vector<SessionSample> fresh,
                                           std::vector<SessionSample> replay,
                                           ReplayPlacement placement, std::uint64_t seed);

  std::size_t size() const { return canonical_.size(); }
  // The session's training set in its canonical order (before any shuffle). The Fisher is
  // averaged over it.
  const std::vector<SessionSample>& samples() const { return canonical_; }
  // The order of epoch `epoch`. Random orders are drawn in sequence: call with 0, 1, 2, ...
  // (asking again for the current epoch is allowed; anything else aborts).
  const std::vector<SessionSample>& epoch(std::int32_t epoch);

 private:
  enum class Kind : std::uint8_t { kFixed, kShuffled, kReplayByFrequency };

  TrainingOrder() = default;

  Kind kind_ = Kind::kFixed;
  std::vector<SessionSample> canonical_;
  std::vector<SessionSample> current_;
  JointShuffle mode_ = JointShuffle::kEachEpoch;               // kShuffled
  std::vector<SessionSample> fresh_;                           // kReplayByFrequency: D_k
  std::vector<SessionSample> replay_;                          // kReplayByFrequency: by key
  ReplayPlacement placement_ = ReplayPlacement::kInterleaved;  // kReplayByFrequency
  std::mt19937_64 rng_;
  std::int32_t current_epoch_ = -1;
};

struct TrainingOrderInput {
  Strategy strategy = Strategy::kFinetuned;
  std::span<const SessionSample> new_samples = {};  // D_k, stream order
  std::span<const SessionSample> replay = {};       // streak: M_{k-1} (any order, buffer weights)
  std::span<const SessionSample> history = {};  // joint: D_0 .. D_{k-1} (any order); else unused
  std::uint64_t seed = kDefaultSeed;            // joint, streak with kShuffled
  JointShuffle joint_shuffle = JointShuffle::kEachEpoch;
  ReplayConfig replay_config = {};  // streak only
};

// The session's order for the strategy (rules in the file comment).
TrainingOrder build_training_order(const TrainingOrderInput& input);

}  // namespace streak::learn
