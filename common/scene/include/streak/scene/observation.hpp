// SPDX-License-Identifier: Apache-2.0
// One observation row of an event log: "from time_min on, object_id is relation location_id"
// (README form (b)). Both ids are dataset node ids, not vocabulary indices; the DayAssembler maps
// and validates them. The batch loader, the raw-form converter and the DDS ingest path all speak
// in these rows, so every path into a day goes through the same validation.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

#include "streak/scene/types.hpp"

namespace streak::scene {

struct Observation {
  double time_min = 0.0;       // minutes since midnight of the day (may exceed 1440)
  std::int32_t object_id = 0;  // dataset id of the node that gets a parent
  Relation relation = Relation::kInside;
  std::int32_t location_id = 0;  // dataset id of its new parent
};

// "INSIDE" / "ON".
std::string_view relation_name(Relation relation);

// Inverse of relation_name; nullopt for anything else (including "NONE").
std::optional<Relation> parse_relation(std::string_view text);

}  // namespace streak::scene
