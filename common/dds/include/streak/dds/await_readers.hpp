// SPDX-License-Identifier: Apache-2.0
// await_readers: hold a volatile stream until its readers are there. A reader receives a volatile
// sample only if the writer had matched it when the sample was written, so a service whose every
// output must reach a known set of readers (the predictor, a watcher) waits for them first.
#pragma once

#include <atomic>
#include <chrono>
#include <string>

#include <spdlog/spdlog.h>

#include "streak/dds/status_reporter.hpp"
#include "streak/dds/writer.hpp"

namespace streak::dds {

// Returns once `n` readers matched `writer` (at once for n <= 0) or stop was requested; kDds when
// timeout_s passed first. Heartbeats `status` while it waits; `hint` ends the error message.
template <class WriterT>
Status await_readers(const WriterT& writer, int n, double timeout_s, const std::atomic<bool>& stop,
                     StatusReporter& status, const std::string& hint) {
  if (n <= 0) return ok_status();
  spdlog::info("waiting for {} reader(s) of {}", n, writer.topic_name());
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::milliseconds(static_cast<std::int64_t>(timeout_s * 1000));
  while (!stop && !writer.wait_for_readers(n, std::chrono::milliseconds(100))) {
    status.heartbeat(msg::STATE_IDLE, std::string("waiting for readers of ") + writer.topic_name());
    if (std::chrono::steady_clock::now() > deadline) {
      return make_error(ErrorCode::kDds, "{} of {} reader(s) of {} after {} s ({})",
                        writer.matched(), n, writer.topic_name(), timeout_s, hint);
    }
  }
  return ok_status();
}

}  // namespace streak::dds
