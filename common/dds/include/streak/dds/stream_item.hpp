// SPDX-License-Identifier: Apache-2.0
// One item of ingest's stream: an observation or a session event. The two topics share one seq,
// which orders them together (graph's Sequencer) and positions every consumer in the stream.
#pragma once

#include <cstdint>
#include <variant>

#include <streak/msg/observation.h>
#include <streak/msg/session.h>

namespace streak::dds {

using StreamItem = std::variant<msg::Observation, msg::SessionEvent>;

inline std::uint64_t seq_of(const StreamItem& item) {
  return std::visit([](const auto& message) { return message.seq(); }, item);
}

}  // namespace streak::dds
