// SPDX-License-Identifier: Apache-2.0
// await_readers: hold a volatile stream until its readers are there. A reader receives a volatile
// sample only if the writer had matched it when the sample was written, so a service whose every
// output must reach a known set of readers (the predictor, a watcher) waits for them first.
#pragma once

#include <atomic>
#include <chrono>
#include <functional>
#include <string>

#include <spdlog/spdlog.h>

#include "streak/dds/status_reporter.hpp"
#include "streak/dds/writer.hpp"

namespace streak::dds {

// How many readers a service waits for before it publishes, and for how long.
struct ReaderWait {
  int n_readers = 0;  // 0: do not wait
  double timeout_s = 60.0;
};

// Returns once wait.n_readers readers matched `writer` (at once for 0) or stop was requested;
// kDds when wait.timeout_s passed first. Calls `while_waiting` every 100 ms meanwhile; `hint`
// ends the error.
template <class WriterT>
Status await_readers(const WriterT& writer, const ReaderWait& wait, const std::atomic<bool>& stop,
                     const std::function<void()>& while_waiting, const std::string& hint) {
  if (wait.n_readers <= 0) return ok_status();
  spdlog::info("waiting for {} reader(s) of {}", wait.n_readers, writer.topic_name());
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::milliseconds(static_cast<std::int64_t>(wait.timeout_s * 1000));
  while (!stop && !writer.wait_for_readers(wait.n_readers, std::chrono::milliseconds(100))) {
    while_waiting();
    if (std::chrono::steady_clock::now() > deadline) {
      return make_error(ErrorCode::kDds, "{} of {} reader(s) of {} after {} s ({})",
                        writer.matched(), wait.n_readers, writer.topic_name(), wait.timeout_s,
                        hint);
    }
  }
  return ok_status();
}

// The same for a service: heartbeats `status` while it waits.
template <class WriterT>
Status await_readers(const WriterT& writer, const ReaderWait& wait, const std::atomic<bool>& stop,
                     StatusReporter& status, const std::string& hint) {
  const auto heartbeat = [&] {
    status.heartbeat(msg::STATE_IDLE, std::string("waiting for readers of ") + writer.topic_name());
  };
  return await_readers(writer, wait, stop, heartbeat, hint);
}

}  // namespace streak::dds
