// SPDX-License-Identifier: Apache-2.0
// State differences and change types (see delta.hpp).
#include "streak/scene/delta.hpp"

#include "streak/core/check.hpp"

namespace streak::scene {

std::vector<NodeIndex> changed_nodes(const ParentVector& before, const ParentVector& after) {
  STREAK_CHECK(before.size() == after.size(), "states of different sizes");
  std::vector<NodeIndex> changed;
  for (std::size_t i = 0; i < before.size(); ++i) {
    if (before[i] != after[i]) changed.push_back(static_cast<NodeIndex>(i));
  }
  return changed;
}

ParentVector home_locations(const Day& first_training_day) {
  return first_training_day.first_state;
}

std::vector<ChangeType> change_types(const Sample& sample, const ParentVector& home) {
  STREAK_CHECK(sample.before.size() == sample.after.size() && home.size() == sample.after.size(),
               "states of different sizes");
  std::vector<ChangeType> types(home.size(), ChangeType::kNone);
  for (std::size_t i = 0; i < home.size(); ++i) {
    if (sample.before[i] == sample.after[i]) continue;
    if (sample.before[i] == home[i]) {
      types[i] = ChangeType::kLeavesHome;
    } else if (sample.after[i] == home[i]) {
      types[i] = ChangeType::kReturnsHome;
    } else {
      types[i] = ChangeType::kOther;
    }
  }
  return types;
}

}  // namespace streak::scene
