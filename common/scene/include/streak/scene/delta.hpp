// SPDX-License-Identifier: Apache-2.0
// Differences between states (algorithm.md section 2): Delta G_t, the nodes whose parent changed
// between consecutive grid points (paper eq. 3), and the per-node change type of a sample
// relative to the node's home location (its parent in the first graph of the training data).
#pragma once

#include <vector>

#include "streak/scene/types.hpp"

namespace streak::scene {

// Ascending indices i with before[i] != after[i]. Both size N.
std::vector<NodeIndex> changed_nodes(const ParentVector& before, const ParentVector& after);

// Size N: the home location of every node, the first graph of the household's first training
// day (Day::first_state).
ParentVector home_locations(const Day& first_training_day);

// Size N: kNone if the parent stays, kLeavesHome if it was at home and moves, kReturnsHome if it
// moves back home, kOther for any other move. home is size N.
std::vector<ChangeType> change_types(const Sample& sample, const ParentVector& home);

}  // namespace streak::scene
