// SPDX-License-Identifier: Apache-2.0
// Names of the replay options (see replay.hpp).
#include "streak/learn/replay.hpp"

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
  for (ReplayPlacement placement :
       {ReplayPlacement::kInterleaved, ReplayPlacement::kBlock, ReplayPlacement::kShuffled}) {
    if (text == replay_placement_name(placement)) return placement;
  }
  return make_error(ErrorCode::kConfig,
                    "unknown replay placement '{}' (interleaved, block or shuffled)", text);
}

const char* replay_weighting_name(ReplayWeighting weighting) {
  switch (weighting) {
    case ReplayWeighting::kNone: return "none";
    case ReplayWeighting::kBuffer: return "buffer";
    case ReplayWeighting::kBalanced: return "balanced";
  }
  return "?";
}

Result<ReplayWeighting> parse_replay_weighting(std::string_view text) {
  for (ReplayWeighting weighting :
       {ReplayWeighting::kNone, ReplayWeighting::kBuffer, ReplayWeighting::kBalanced}) {
    if (text == replay_weighting_name(weighting)) return weighting;
  }
  return make_error(ErrorCode::kConfig, "unknown replay weighting '{}' (none, buffer or balanced)",
                    text);
}

}  // namespace streak::learn
