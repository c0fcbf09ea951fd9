// SPDX-License-Identifier: Apache-2.0
// Deterministic per-session training orders (see training_order.hpp for the rules).
#include "streak/learn/training_order.hpp"

#include <algorithm>
#include <limits>
#include <utility>

#include "streak/core/check.hpp"
#include "streak/core/enum_names.hpp"

namespace streak::learn {
namespace {

void sort_by_key(std::vector<SessionSample>& samples) {
  std::sort(samples.begin(), samples.end(),
            [](const SessionSample& a, const SessionSample& b) { return a.key < b.key; });
}

// The loss factor of every step (replay.hpp): replay's incoming weight is its buffer weight.
void set_loss_weights(ReplayWeighting weighting, std::vector<SessionSample>& fresh,
                      std::vector<SessionSample>& replay) {
  const auto n = static_cast<double>(fresh.size());
  const auto m = static_cast<double>(replay.size());
  for (SessionSample& item : fresh) {
    item.weight =
        weighting == ReplayWeighting::kBalanced && m > 0 ? static_cast<float>(m / n) : 1.0f;
  }
  for (SessionSample& item : replay) {
    switch (weighting) {
      case ReplayWeighting::kNone: item.weight = 1.0f; break;
      case ReplayWeighting::kBuffer: break;  // as the buffer gave it
      case ReplayWeighting::kBalanced: item.weight = static_cast<float>(n / m); break;
      case ReplayWeighting::kFrequency: break;  // the draw's (draw_by_weight sets 1)
    }
  }
}

// D_k and replay in the order placement gives (kShuffled: the union by key, shuffled by rng).
std::vector<SessionSample> place(std::vector<SessionSample> fresh,
                                 const std::vector<SessionSample>& replay,
                                 ReplayPlacement placement, std::mt19937_64& rng) {
  if (placement == ReplayPlacement::kInterleaved) return interleave_evenly(fresh, replay);
  fresh.insert(fresh.end(), replay.begin(), replay.end());
  if (placement == ReplayPlacement::kShuffled) {
    sort_by_key(fresh);
    shuffle_in_place(fresh, rng);
  }
  return fresh;
}

}  // namespace

const char* strategy_name(Strategy strategy) {
  switch (strategy) {
    case Strategy::kFinetuned: return "finetuned";
    case Strategy::kJoint: return "joint";
    case Strategy::kStreak: return "streak";
  }
  return "?";
}

Result<Strategy> parse_strategy(std::string_view text) {
  if (text == "complete") return Strategy::kJoint;
  for (Strategy strategy : {Strategy::kFinetuned, Strategy::kJoint, Strategy::kStreak}) {
    if (text == strategy_name(strategy)) return strategy;
  }
  return make_error(ErrorCode::kConfig,
                    "unknown strategy '{}' (finetuned, joint (or complete), streak)", text);
}

const char* joint_shuffle_name(JointShuffle shuffle) {
  switch (shuffle) {
    case JointShuffle::kEachEpoch: return "epoch";
    case JointShuffle::kOnce: return "once";
  }
  return "?";
}

Result<JointShuffle> parse_joint_shuffle(std::string_view text) {
  return parse_enum(text, std::array{JointShuffle::kEachEpoch, JointShuffle::kOnce},
                    joint_shuffle_name, "joint shuffle");
}

std::uint64_t uniform_below(std::mt19937_64& rng, std::uint64_t bound) {
  STREAK_CHECK(bound >= 1, "uniform_below: bound must be >= 1");
  // Reject the lowest (2^64 mod bound) draws so every residue is equally likely.
  const std::uint64_t threshold = (std::numeric_limits<std::uint64_t>::max() - bound + 1) % bound;
  for (;;) {
    const std::uint64_t draw = rng();
    if (draw >= threshold) return draw % bound;
  }
}

std::vector<SessionSample> interleave_evenly(std::span<const SessionSample> stream,
                                             std::span<const SessionSample> replay) {
  const std::size_t n = stream.size();
  const std::size_t m = replay.size();
  std::vector<SessionSample> merged;
  merged.reserve(n + m);
  std::size_t next_new = 0;
  for (std::size_t r = 0; r < m; ++r) {
    // Replay sample r goes right after the first floor((r + 1) n / (m + 1)) new samples.
    const std::size_t position = (r + 1) * n / (m + 1);
    while (next_new < position) merged.push_back(stream[next_new++]);
    merged.push_back(replay[r]);
  }
  while (next_new < n) merged.push_back(stream[next_new++]);
  return merged;
}

std::vector<SessionSample> draw_by_weight(std::span<const SessionSample> replay,
                                          std::mt19937_64& rng) {
  const std::size_t m = replay.size();
  double total = 0.0;
  for (const SessionSample& item : replay) {
    STREAK_CHECK(item.weight >= 0.0f, "draw_by_weight: negative weight");
    total += item.weight;
  }
  std::vector<SessionSample> drawn;
  if (m == 0) return drawn;
  STREAK_CHECK(total > 0.0, "draw_by_weight: the weights sum to 0");
  drawn.reserve(m);
  // One offset u in (0, 1) for the epoch; draw i takes the sample whose cumulative-weight
  // interval holds (i + u) total / m.
  constexpr std::uint64_t kSteps = std::uint64_t{1} << 53;
  const double offset = (static_cast<double>(uniform_below(rng, kSteps)) + 0.5) / kSteps;
  std::size_t s = 0;
  double cumulative = replay[0].weight;
  for (std::size_t i = 0; i < m; ++i) {
    const double target = (static_cast<double>(i) + offset) * total / static_cast<double>(m);
    while (cumulative <= target && s + 1 < m) cumulative += replay[++s].weight;
    drawn.push_back(replay[s]);
    drawn.back().weight = 1.0f;
  }
  return drawn;
}

TrainingOrder TrainingOrder::fixed(std::vector<SessionSample> samples) {
  TrainingOrder order;
  order.canonical_ = std::move(samples);
  return order;
}

TrainingOrder TrainingOrder::shuffled(std::vector<SessionSample> samples, std::uint64_t seed,
                                      JointShuffle shuffle) {
  TrainingOrder order;
  order.canonical_ = std::move(samples);
  order.kind_ = Kind::kShuffled;
  order.mode_ = shuffle;
  order.rng_.seed(seed);
  return order;
}

TrainingOrder TrainingOrder::replay_by_frequency(std::vector<SessionSample> fresh,
                                                 std::vector<SessionSample> replay,
                                                 ReplayPlacement placement, std::uint64_t seed) {
  TrainingOrder order;
  order.kind_ = Kind::kReplayByFrequency;
  order.canonical_ = interleave_evenly(fresh, replay);
  for (SessionSample& item : order.canonical_) item.weight = 1.0f;
  order.fresh_ = std::move(fresh);
  order.replay_ = std::move(replay);
  order.placement_ = placement;
  order.rng_.seed(seed);
  return order;
}

const std::vector<SessionSample>& TrainingOrder::epoch(std::int32_t epoch) {
  if (kind_ == Kind::kFixed) return canonical_;
  STREAK_CHECK(epoch == current_epoch_ || epoch == current_epoch_ + 1,
               "TrainingOrder::epoch: random epochs must be asked for in sequence");
  if (epoch == current_epoch_) return current_;
  current_epoch_ = epoch;
  if (kind_ == Kind::kReplayByFrequency) {
    current_ = place(fresh_, draw_by_weight(replay_, rng_), placement_, rng_);
  } else if (epoch == 0 || mode_ == JointShuffle::kEachEpoch) {
    current_ = canonical_;
    shuffle_in_place(current_, rng_);
  }
  return current_;
}

TrainingOrder build_training_order(const TrainingOrderInput& input) {
  std::vector<SessionSample> fresh(input.new_samples.begin(), input.new_samples.end());
  if (input.strategy != Strategy::kStreak) {
    for (SessionSample& item : fresh) item.weight = 1.0f;
  }
  switch (input.strategy) {
    case Strategy::kFinetuned: return TrainingOrder::fixed(std::move(fresh));
    case Strategy::kStreak: {
      std::vector<SessionSample> replay(input.replay.begin(), input.replay.end());
      sort_by_key(replay);
      set_loss_weights(input.replay_config.weighting, fresh, replay);
      if (input.replay_config.weighting == ReplayWeighting::kFrequency && !replay.empty()) {
        return TrainingOrder::replay_by_frequency(std::move(fresh), std::move(replay),
                                                  input.replay_config.placement, input.seed);
      }
      switch (input.replay_config.placement) {
        case ReplayPlacement::kInterleaved:
          return TrainingOrder::fixed(interleave_evenly(fresh, replay));
        case ReplayPlacement::kBlock:
          fresh.insert(fresh.end(), replay.begin(), replay.end());
          return TrainingOrder::fixed(std::move(fresh));
        case ReplayPlacement::kShuffled:
          fresh.insert(fresh.end(), replay.begin(), replay.end());
          sort_by_key(fresh);
          return TrainingOrder::shuffled(std::move(fresh), input.seed, JointShuffle::kEachEpoch);
      }
      break;
    }
    case Strategy::kJoint: {
      std::vector<SessionSample> all(input.history.begin(), input.history.end());
      for (SessionSample& item : all) item.weight = 1.0f;
      all.insert(all.end(), fresh.begin(), fresh.end());
      sort_by_key(all);
      return TrainingOrder::shuffled(std::move(all), input.seed, input.joint_shuffle);
    }
  }
  STREAK_CHECK(false, "build_training_order: unknown strategy");
  return TrainingOrder::fixed({});
}

}  // namespace streak::learn
