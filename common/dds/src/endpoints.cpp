// SPDX-License-Identifier: Apache-2.0
// The shutdown drain of a service's writers (see endpoints.hpp).
#include "streak/dds/endpoints.hpp"

#include <algorithm>

#include <spdlog/spdlog.h>

namespace streak::dds {

bool Endpoints::drain(std::chrono::milliseconds bound) const {
  const auto deadline = std::chrono::steady_clock::now() + bound;
  bool all = true;
  for (const Drain& each : drains_) {
    const auto left = std::max(std::chrono::milliseconds(0),
                               std::chrono::duration_cast<std::chrono::milliseconds>(
                                   deadline - std::chrono::steady_clock::now()));
    if (!each.wait(left)) {
      spdlog::warn("{}: not every reader of {} acknowledged within {} s of stopping", service_,
                   each.topic, std::chrono::duration_cast<std::chrono::seconds>(bound).count());
      all = false;
    }
  }
  return all;
}

}  // namespace streak::dds
