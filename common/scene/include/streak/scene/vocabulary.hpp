// SPDX-License-Identifier: Apache-2.0
// The node vocabulary shared by every household (algorithm.md section 1: for HOMER the 108 nodes
// of union_nodes.csv, in the published order) and a household's own node list mapped onto it.
// The vocabulary also gives the dynamic mask D, the evaluated nodes and the initial state in
// which a node a household lacks sits forever.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>

#include "streak/core/result.hpp"
#include "streak/scene/types.hpp"

namespace streak::scene {

// reader.py's nonstatic rule: every category but Rooms, Furniture, Decor and Appliances moves.
bool is_movable_category(std::string_view category);
// Rooms are the only nodes without a parent.
bool is_room_category(std::string_view category);

class Vocabulary {
 public:
  Vocabulary() = default;
  // nodes in vocabulary order; initial_parent are vocabulary indices (kNoParent for rooms).
  // kValidation for a duplicate id, an initial parent out of range, or a room with a parent.
  static Result<Vocabulary> from_nodes(std::vector<Node> nodes);

  std::int32_t size() const { return static_cast<std::int32_t>(nodes_.size()); }
  const Node& node(NodeIndex i) const { return nodes_[static_cast<std::size_t>(i)]; }
  const std::vector<Node>& nodes() const { return nodes_; }
  std::optional<NodeIndex> index_of(std::int32_t id) const;
  bool is_room(NodeIndex i) const { return is_room_category(node(i).category); }

  // N x N: D(i, j) = 1 iff node i is movable and j != i.
  Eigen::MatrixXf dynamic_mask() const;
  // Indices of the movable nodes (the rows of D that are not zero), ascending.
  const std::vector<NodeIndex>& evaluated_nodes() const { return evaluated_; }
  // Size N: every node's initial parent; kNoParent for rooms.
  ParentVector initial_state() const;

 private:
  std::vector<Node> nodes_;
  std::unordered_map<std::int32_t, NodeIndex> index_by_id_;
  std::vector<NodeIndex> evaluated_;
};

// Reads union_nodes.csv (union_index,id,class_name,category,movable,initial_relation,
// initial_location_id,households). Errors name the file and line.
Result<Vocabulary> load_vocabulary(const std::filesystem::path& path);

// A household's own nodes (nodes.csv order, reader.py's matrix order) and where each sits in the
// vocabulary.
class HouseholdNodes {
 public:
  HouseholdNodes() = default;
  // nodes in household order (initial_parent unused); origins[i] names where node i was read
  // ("FILE:LINE"), for the error when its id is not in the vocabulary or is repeated.
  static Result<HouseholdNodes> create(const Vocabulary& vocabulary, std::vector<Node> nodes,
                                       const std::vector<std::string>& origins);

  std::int32_t size() const { return static_cast<std::int32_t>(nodes_.size()); }
  const Node& node(std::int32_t local) const { return nodes_[static_cast<std::size_t>(local)]; }
  const std::vector<Node>& nodes() const { return nodes_; }
  // Vocabulary index of household node `local`.
  NodeIndex vocabulary_index(std::int32_t local) const {
    return vocabulary_index_[static_cast<std::size_t>(local)];
  }
  // Vocabulary index of a dataset id the household has; nullopt if it lacks it.
  std::optional<NodeIndex> vocabulary_index_of(std::int32_t id) const;
  std::int32_t n_movable() const;

 private:
  std::vector<Node> nodes_;
  std::vector<NodeIndex> vocabulary_index_;
  std::unordered_map<std::int32_t, NodeIndex> vocabulary_index_by_id_;
};

// Reads a household's nodes.csv (index,id,class_name,category,movable) and maps it onto the
// vocabulary; an id missing from the vocabulary is an error naming the file and line.
Result<HouseholdNodes> load_household_nodes(const std::filesystem::path& path,
                                            const Vocabulary& vocabulary);

}  // namespace streak::scene
