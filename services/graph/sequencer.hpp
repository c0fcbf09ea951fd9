// SPDX-License-Identifier: Apache-2.0
// Sequencer: puts the items of two topics back into their producer's order. DDS keeps order
// within one topic but not across topics, so observations and session events carry one shared
// seq; items wait here until every earlier seq has arrived. A restarted graph service starts at
// its checkpoint's seq; ingest resends from there (streak/graph/position).
#pragma once

#include <cstdint>
#include <map>
#include <optional>

#include "streak/dds/stream_item.hpp"

namespace streak::services {

using dds::seq_of;
using dds::StreamItem;

class Sequencer {
 public:
  explicit Sequencer(std::uint64_t next_seq = 1) : next_seq_(next_seq) {}
  // Takes an item; false if its seq was already delivered (a duplicate).
  bool push(StreamItem item);
  // The next item in seq order, if it has arrived.
  std::optional<StreamItem> pop();
  std::size_t n_waiting() const { return waiting_.size(); }
  // The seq the stream waits for.
  std::uint64_t next_seq() const { return next_seq_; }

 private:
  std::uint64_t next_seq_ = 1;
  std::map<std::uint64_t, StreamItem> waiting_;
};

}  // namespace streak::services
