// SPDX-License-Identifier: Apache-2.0
// PeerWatchdog: no silent stall when two secured participants never authenticate each other.
// Fast DDS 2.9 does not retry a PKI-DH handshake that stalled (on a loaded machine one pair in a
// few runs never completes, and a participant announcing another's GUID prefix can make a
// participant forget an authenticated peer for good), and nothing flows between such a pair.
// Only a new participant on one side authenticates afresh. So the watchdog names every peer that
// announces an identity and stays unauthenticated (which role, which topics, since when) after
// half the timeout, and at the timeout stops the service with an error: its supervisor (the
// launcher, compose's or systemd's restart) starts it again as a new participant, and the
// service's own crash safety makes the restart lose nothing.
#pragma once

#include <atomic>
#include <chrono>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <thread>

#include "streak/dds/context.hpp"

namespace streak::dds {

// "train (streak-train, b8.62...) not authenticated for 16 s: streak/model/snapshot, ..."
std::string describe(const ServiceContext::UnauthenticatedPeer& peer);

class PeerWatchdog {
 public:
  // timeout 0: never stops the service (it still names the peers).
  PeerWatchdog(const ServiceContext& ctx, std::chrono::milliseconds timeout,
               const std::atomic<bool>& stop_requested);
  ~PeerWatchdog();
  PeerWatchdog(const PeerWatchdog&) = delete;
  PeerWatchdog& operator=(const PeerWatchdog&) = delete;

  // Set when stop was requested or a peer timed out: what the service runs until.
  const std::atomic<bool>& stop() const { return stop_; }
  // Why the watchdog stopped the service, if it did.
  std::optional<Error> failure() const;

 private:
  void watch();

  const ServiceContext& ctx_;
  const std::chrono::milliseconds timeout_;
  const std::atomic<bool>& stop_requested_;
  std::atomic<bool> stop_{false};
  std::atomic<bool> done_{false};
  std::set<std::string> named_;  // watch thread only
  mutable std::mutex failure_mutex_;
  std::optional<Error> failure_;
  std::thread thread_;
};

}  // namespace streak::dds
