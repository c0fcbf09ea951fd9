// SPDX-License-Identifier: Apache-2.0
// The scene-graph vocabulary of STREAK (algorithm.md sections 1-2): a state is an in-tree given as
// a parent vector over a fixed node vocabulary; a sample is the pair of consecutive grid states.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace streak::scene {

// Index of a node in the vocabulary (0..N-1); kNoParent marks a root (a room).
using NodeIndex = std::int32_t;
inline constexpr NodeIndex kNoParent = -1;

// parent[i] = vocabulary index of node i's parent, kNoParent for rooms.  Size N.
using ParentVector = std::vector<NodeIndex>;

enum class Relation : std::uint8_t { kInside = 0, kOn = 1 };

// Per node and sample (algorithm.md section 2): relative to the node's home location, its parent
// in the first graph of the training data.
enum class ChangeType : std::uint8_t {
  kNone = 0,         // same parent at t and t + dt
  kLeavesHome = 1,   // was at home, moves elsewhere
  kOther = 2,        // any other move
  kReturnsHome = 3,  // moves back to its home location
};

struct Node {
  std::int32_t id = 0;     // dataset node id (e.g. HOMER's VirtualHome id)
  std::string class_name;  // "mug"
  std::string category;    // "Rooms", "Furniture", "Decor", "Appliances", "Props", ...
  bool movable = false;    // false for Rooms, Furniture, Decor, Appliances
  NodeIndex initial_parent = kNoParent;  // where a node a household lacks sits forever
};

// A training or test sample: input state G_{t-dt}, target state G_t, grid time t (minutes since
// midnight of the day; may exceed 1440). This is reader.py's make_pairwise pairing.
struct Sample {
  double time_min = 0.0;
  ParentVector before;  // size N
  ParentVector after;   // size N
};

enum class Split : std::uint8_t { kTrain = 0, kTest = 1 };

// One day of one household: its samples in time order.
struct Day {
  Split split = Split::kTrain;
  std::int32_t index = 0;       // day number within the split (file NNN.csv)
  double first_time_min = 0.0;  // time of the first observation
  double last_time_min = 0.0;   // time of the last state (the day's end)
  std::vector<Sample> samples;
  ParentVector first_state;  // size N: the day's first graph (state at first_time_min)
  std::int32_t n_moves = 0;  // change rows: observations after the first-time rows
};

}  // namespace streak::scene
