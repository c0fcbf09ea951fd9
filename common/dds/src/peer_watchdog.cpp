// SPDX-License-Identifier: Apache-2.0
// The watchdog of pairs that never authenticated (see peer_watchdog.hpp).
#include "streak/dds/peer_watchdog.hpp"

#include <spdlog/spdlog.h>

namespace streak::dds {

std::string describe(const ServiceContext::UnauthenticatedPeer& peer) {
  return fmt::format("{} ({}, {}) not authenticated for {:.0f} s{}{}", role_name(peer.role),
                     peer.name, peer.participant,
                     std::chrono::duration<double>(peer.waiting).count(),
                     peer.topics.empty() ? "" : ": ", fmt::join(peer.topics, ", "));
}

PeerWatchdog::PeerWatchdog(const ServiceContext& ctx, std::chrono::milliseconds timeout,
                           const std::atomic<bool>& stop_requested)
    : ctx_(ctx), timeout_(timeout), stop_requested_(stop_requested), thread_([this] { watch(); }) {}

PeerWatchdog::~PeerWatchdog() {
  done_ = true;
  thread_.join();
}

std::optional<Error> PeerWatchdog::failure() const {
  std::lock_guard lock(failure_mutex_);
  return failure_;
}

void PeerWatchdog::watch() {
  // Named at half the timeout (30 s unless set: a handshake takes well under a second).
  const auto name_after = timeout_.count() > 0 ? timeout_ / 2 : std::chrono::milliseconds(15'000);
  while (!done_) {
    if (stop_requested_) stop_ = true;
    for (const auto& peer : ctx_.unauthenticated_peers(name_after)) {
      if (named_.insert(peer.participant).second) {
        spdlog::warn("peer {}{}", describe(peer),
                     timeout_.count() > 0
                         ? fmt::format("; this service starts afresh at {} s",
                                       std::chrono::duration<double>(timeout_).count())
                         : std::string());
      }
      if (timeout_.count() > 0 && peer.waiting >= timeout_ && !stop_) {
        std::lock_guard lock(failure_mutex_);
        failure_ = make_error(ErrorCode::kDds,
                              "peer {}: stopping, so that a new participant authenticates "
                              "afresh (Fast DDS 2.9 does not retry a stalled handshake)",
                              describe(peer));
        spdlog::error("{}", failure_->message);
        stop_ = true;
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
}

}  // namespace streak::dds
