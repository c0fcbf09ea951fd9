// SPDX-License-Identifier: Apache-2.0
// Which snapshot predict may use, and when (see model_gate.hpp).
#include "model_gate.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "streak/dds/model_version.hpp"
#include "streak/dds/topics.hpp"

namespace streak::services {
namespace {

// Trained GTM parameters stay within a few units; a snapshot with any beyond this is not a model
// the trainer made (the forgeries seen were +-1e30), and would overflow float activations.
constexpr float kMaxAbsParameter = 1e3f;

}  // namespace

std::uint32_t newest_model_for(std::int32_t session, bool test_day) {
  // A test day is scored by its own session's model, a training day by the previous one's.
  const std::int64_t version = dds::model_version_for(std::int64_t{session} - (test_day ? 0 : 1));
  return static_cast<std::uint32_t>(std::max<std::int64_t>(version, 0));
}

std::uint32_t newest_model_in_reach(std::int64_t newest_state_session, std::uint32_t in_use) {
  if (newest_state_session < 0) return kNewestModel;
  // The model of session k comes after k's training-day states: v(k + 1) at most; and the
  // version after the one in use, as the trainer publishes them.
  const std::int64_t by_states = dds::model_version_for(newest_state_session);
  const std::int64_t next = std::int64_t{in_use} + 1;
  return static_cast<std::uint32_t>(
      std::min<std::int64_t>(std::max(by_states, next), std::numeric_limits<std::uint32_t>::max()));
}

void ModelGate::offer(msg::ModelSnapshot&& snapshot, dds::StatusReporter& status) {
  std::lock_guard lock(mutex_);
  const std::uint32_t version = snapshot.version();
  pending_.insert_or_assign(version, std::move(snapshot));
  // Adoption takes the newest a state allows and drops the older ones; far-future versions (a
  // forged one waits here for good) are what a flood would add.
  while (pending_.size() > kMaxPendingModels) {
    const auto newest = std::prev(pending_.end());
    status.reject(
        dds::topics::kModelSnapshots.name, fmt::format("model v{}", newest->first),
        fmt::format("more than {} models wait for their session's states", kMaxPendingModels));
    pending_.erase(newest);
  }
}

std::optional<msg::ModelSnapshot> ModelGate::take(std::uint32_t max_version) {
  std::lock_guard lock(mutex_);
  const auto end = pending_.upper_bound(max_version);
  if (end == pending_.begin()) return std::nullopt;
  msg::ModelSnapshot snapshot = std::move(std::prev(end)->second);
  pending_.erase(pending_.begin(), end);  // the older ones are superseded
  return snapshot;
}

std::optional<std::string> ModelGate::problem(const msg::ModelSnapshot& snapshot,
                                              std::uint32_t in_use) const {
  if (snapshot.version() == 0) return "version 0 is reserved for 'no model yet'";
  if (!dds::is_version_of(snapshot.version(), snapshot.session())) return dds::kModelVersionRule;
  if (snapshot.version() <= in_use) {
    // The trainer's versions only grow (sessions completed); an equal or older one is a replay
    // or a forgery, never a model to go back to.
    return fmt::format("version is not newer than v{} in use", in_use);
  }
  if (snapshot.n_nodes() != n_nodes_) {
    return fmt::format("n_nodes {} but the vocabulary has {}", snapshot.n_nodes(), n_nodes_);
  }
  if (snapshot.hidden() != hidden_) {
    return fmt::format("hidden width {}, expected {}", snapshot.hidden(), hidden_);
  }
  const auto& parameters = snapshot.parameters();
  if (parameters.size() != n_params_) {
    return fmt::format("{} parameters, expected {} for N = {}", parameters.size(), n_params_,
                       n_nodes_);
  }
  for (std::size_t i = 0; i < parameters.size(); ++i) {
    if (!std::isfinite(parameters[i])) return fmt::format("parameter {} is not finite", i);
    if (std::abs(parameters[i]) > kMaxAbsParameter) {
      return fmt::format("parameter {} = {:g} is outside +-{:g}", i, parameters[i],
                         kMaxAbsParameter);
    }
  }
  return std::nullopt;
}

}  // namespace streak::services
