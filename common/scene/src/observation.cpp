// SPDX-License-Identifier: Apache-2.0
// Text form of the two relations an observation row may carry.
#include "streak/scene/observation.hpp"

namespace streak::scene {

std::string_view relation_name(Relation relation) {
  return relation == Relation::kInside ? "INSIDE" : "ON";
}

std::optional<Relation> parse_relation(std::string_view text) {
  if (text == "INSIDE") return Relation::kInside;
  if (text == "ON") return Relation::kOn;
  return std::nullopt;
}

}  // namespace streak::scene
