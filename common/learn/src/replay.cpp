// SPDX-License-Identifier: Apache-2.0
// Names of the replay options (see replay.hpp).
#include "streak/learn/replay.hpp"

#include "streak/core/enum_names.hpp"

namespace streak::learn {

const char* replay_placement_name(ReplayPlacement placement) {
  switch (placement) {
    case ReplayPlacement::kInterleaved: return "interleaved";
    case ReplayPlacement::kBlock: return "block";
    case ReplayPlacement::kShuffled: return "shuffled";
  }
  return "?";
}

Result<ReplayPlacement> parse_replay_placement(std::string_view text) {
  return parse_enum(text,
                    std::array{ReplayPlacement::kInterleaved, ReplayPlacement::kBlock,
                               ReplayPlacement::kShuffled},
                    replay_placement_name, "replay placement");
}

const char* replay_weighting_name(ReplayWeighting weighting) {
  switch (weighting) {
    case ReplayWeighting::kNone: return "none";
    case ReplayWeighting::kBuffer: return "buffer";
    case ReplayWeighting::kBalanced: return "balanced";
    case ReplayWeighting::kFrequency: return "frequency";
  }
  return "?";
}

Result<ReplayWeighting> parse_replay_weighting(std::string_view text) {
  return parse_enum(text,
                    std::array{ReplayWeighting::kNone, ReplayWeighting::kBuffer,
                               ReplayWeighting::kBalanced, ReplayWeighting::kFrequency},
                    replay_weighting_name, "replay weighting");
}

}  // namespace streak::learn
