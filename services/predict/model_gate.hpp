// SPDX-License-Identifier: Apache-2.0
// ModelGate: which model snapshot predict may use, and when. Snapshots wait here (at most
// kMaxPendingModels, by version) until the states reach their session, so a snapshot that
// arrives early (across hosts, or a forged far-future version) never blocks the genuine ones;
// one taken is checked against the vocabulary and the model in use before it is built.
#pragma once

#include <cstdint>
#include <limits>
#include <map>
#include <mutex>
#include <optional>
#include <string>

#include <streak/msg/model.h>

#include "streak/dds/status_reporter.hpp"

namespace streak::services {

inline constexpr std::uint32_t kNewestModel = std::numeric_limits<std::uint32_t>::max();

// The newest model that may answer a state of session `session` (await_model): v(k+1), trained
// on it, for its test days; v(k), trained before it, for its training days.
std::uint32_t newest_model_for(std::int32_t session, bool test_day);
// Without await_model, the newest version a snapshot may have to be adopted now: any before the
// first state (newest_state_session -1); after it, the model of the newest session the states
// reached, or the version after the one in use.
std::uint32_t newest_model_in_reach(std::int64_t newest_state_session, std::uint32_t in_use);

class ModelGate {
 public:
  // Models waiting for their session's states: a session each, far more than the few a pipeline
  // has in flight.
  static constexpr std::size_t kMaxPendingModels = 64;

  // n_nodes, hidden, n_params: what a snapshot for this vocabulary must have.
  ModelGate(std::uint32_t n_nodes, std::uint32_t hidden, std::size_t n_params)
      : n_nodes_(n_nodes), hidden_(hidden), n_params_(n_params) {}

  // Listener thread: the snapshot waits (replacing one of its version); beyond the bound the
  // newest waiting is dropped and reported on status.
  void offer(msg::ModelSnapshot&& snapshot, dds::StatusReporter& status);
  // The newest waiting snapshot of a version up to max_version; it and the older ones leave.
  std::optional<msg::ModelSnapshot> take(std::uint32_t max_version);
  // Why a taken snapshot may not replace the model in use (version in_use), or nullopt.
  std::optional<std::string> problem(const msg::ModelSnapshot& snapshot,
                                     std::uint32_t in_use) const;

 private:
  std::uint32_t n_nodes_;
  std::uint32_t hidden_;
  std::size_t n_params_;
  std::mutex mutex_;
  std::map<std::uint32_t, msg::ModelSnapshot> pending_;  // by version
};

}  // namespace streak::services
