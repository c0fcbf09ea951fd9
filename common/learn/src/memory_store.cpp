// SPDX-License-Identifier: Apache-2.0
// InMemoryStore: the memory buffer held in process (see memory_store.hpp).
#include "streak/learn/memory_store.hpp"

#include <algorithm>
#include <utility>

namespace streak::learn {

Result<std::vector<MemorySession>> InMemoryStore::list_sessions() const {
  std::vector<MemorySession> sessions;
  sessions.reserve(sessions_.size());
  for (const auto& [session, entry] : sessions_) sessions.push_back(entry.info);
  return sessions;
}

Result<std::vector<MemorySample>> InMemoryStore::load_session(std::int32_t session) const {
  const auto it = sessions_.find(session);
  if (it == sessions_.end()) {
    return make_error(ErrorCode::kState, "memory store: session {} is not held", session);
  }
  return it->second.samples;
}

Status InMemoryStore::replace_session(const MemorySession& info,
                                      std::vector<MemorySample> samples) {
  for (const MemorySample& sample : samples) {
    if (sample.key.session != info.session) {
      return make_error(ErrorCode::kValidation,
                        "memory store: a sample of session {} offered for session {}",
                        sample.key.session, info.session);
    }
  }
  std::sort(samples.begin(), samples.end(),
            [](const MemorySample& a, const MemorySample& b) { return a.key < b.key; });
  sessions_[info.session] = Entry{info, std::move(samples)};
  return ok_status();
}

Status InMemoryStore::clear() {
  sessions_.clear();
  return ok_status();
}

Result<std::vector<MemorySample>> load_all(const MemoryStore& store) {
  auto sessions = store.list_sessions();
  if (!sessions) return sessions.error();
  std::vector<MemorySample> all;
  for (const MemorySession& info : *sessions) {
    auto samples = store.load_session(info.session);
    if (!samples) return samples.error();
    for (MemorySample& sample : *samples) all.push_back(std::move(sample));
  }
  return all;
}

}  // namespace streak::learn
