// SPDX-License-Identifier: Apache-2.0
// Reordering of observations and session events by their shared seq.
#include "sequencer.hpp"

namespace streak::services {

bool Sequencer::push(StreamItem item) {
  const std::uint64_t seq = seq_of(item);
  if (seq < next_seq_ || waiting_.count(seq) != 0) return false;
  waiting_.emplace(seq, std::move(item));
  return true;
}

std::optional<StreamItem> Sequencer::pop() {
  auto first = waiting_.begin();
  if (first == waiting_.end() || first->first != next_seq_) return std::nullopt;
  StreamItem item = std::move(first->second);
  waiting_.erase(first);
  ++next_seq_;
  return item;
}

}  // namespace streak::services
