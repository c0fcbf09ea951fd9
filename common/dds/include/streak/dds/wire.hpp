// SPDX-License-Identifier: Apache-2.0
// Conversions between the scene layer's types and the IDL messages, and the checks a message from
// the wire must pass (sizes, index ranges) before the scene layer may use it.
#pragma once

#include <string>
#include <vector>

#include <streak/msg/graph.h>
#include <streak/msg/observation.h>
#include <streak/msg/sample.h>
#include <streak/msg/session.h>

#include "streak/core/result.hpp"
#include "streak/scene/live_clock.hpp"
#include "streak/scene/observation.hpp"
#include "streak/scene/types.hpp"

namespace streak::dds {

msg::Split to_msg(scene::Split split);
scene::Split from_msg(msg::Split split);
std::uint8_t split_octet(scene::Split split);
msg::Relation to_msg(scene::Relation relation);

// Parent vector <-> sequence<short>; from_wire checks the size n and every index in [-1, n).
std::vector<std::int16_t> to_wire(const scene::ParentVector& parent);
Result<scene::ParentVector> from_wire(const std::vector<std::int16_t>& parent, std::size_t n);

// Observation message -> scene row; kValidation for a household name, split, day or time out of
// range (scene/limits.hpp) or a relation outside the enum. Ids are the DayAssembler's to check.
Result<scene::Observation> from_msg(const msg::Observation& message);

// A robot's observation -> RobotReport; kValidation for a household name out of range
// (scene/limits.hpp) or a relation outside the enum. Its stamp is the reorder window's to check,
// its ids the household's.
Result<scene::RobotReport> from_msg(const msg::RobotObservation& message);

// A TrainingSample message -> scene Sample, checking its key and time against scene/limits.hpp
// (session, day and index in range, split 0 or 1, a household name, a finite day time) and both
// vectors against the vocabulary size. The key itself is the caller's (message fields).
Result<scene::Sample> from_msg(const msg::TrainingSample& message, std::size_t n_nodes);

// The checks a SessionEvent must pass before it may open a session or a day: a household name,
// session, split, day and day counts in range (scene/limits.hpp), a known kind, and day times for
// DAY_BEGIN / DAY_END. kValidation with the reason.
Status check_session_event(const msg::SessionEvent& event);

}  // namespace streak::dds
