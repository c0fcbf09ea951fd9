// SPDX-License-Identifier: Apache-2.0
// raise_to: an atomic that only grows (the newest position or model version seen by a listener
// thread while the service thread reads it).
#pragma once

#include <atomic>

namespace streak {

// value = max(value, candidate), atomically.
template <class T>
void raise_to(std::atomic<T>& value, T candidate) {
  T seen = value.load();
  while (candidate > seen && !value.compare_exchange_weak(seen, candidate)) {
  }
}

}  // namespace streak
