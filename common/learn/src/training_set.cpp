// SPDX-License-Identifier: Apache-2.0
// The training-set rule (see training_set.hpp).
#include "streak/learn/training_set.hpp"

#include <algorithm>

namespace streak::learn {

TrainingSet TrainingSet::compose(Strategy strategy, std::span<const SessionSample> fresh,
                                 std::span<const std::vector<SessionSample>> past_sessions,
                                 std::span<const MemorySample> memory) {
  TrainingSet set;
  set.fresh.assign(fresh.begin(), fresh.end());
  if (draws_on_past_sessions(strategy)) {
    for (const std::vector<SessionSample>& session : past_sessions) {
      set.others.insert(set.others.end(), session.begin(), session.end());
    }
  } else if (draws_on_memory(strategy)) {
    set.others.reserve(memory.size());
    for (const MemorySample& kept : memory) {
      set.others.push_back(SessionSample{kept.key, &kept.sample, static_cast<float>(kept.weight)});
    }
  }
  return set;
}

TrainingSet TrainingSet::split(std::int32_t session, std::span<const SessionSample> samples) {
  TrainingSet set;
  for (const SessionSample& sample : samples) {
    (sample.key.session == session ? set.fresh : set.others).push_back(sample);
  }
  const auto by_key = [](const SessionSample& a, const SessionSample& b) { return a.key < b.key; };
  std::sort(set.fresh.begin(), set.fresh.end(), by_key);
  std::sort(set.others.begin(), set.others.end(), by_key);
  return set;
}

std::vector<SessionSample> TrainingSet::all() const {
  std::vector<SessionSample> out = fresh;
  out.insert(out.end(), others.begin(), others.end());
  return out;
}

}  // namespace streak::learn
