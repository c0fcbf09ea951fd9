// SPDX-License-Identifier: Apache-2.0
// The shared node vocabulary: construction with validation, the dynamic mask, and the reader of
// union_nodes.csv (whose initial parents are ids resolved to indices once every row is read).
#include "streak/scene/vocabulary.hpp"

#include "detail/csv_reader.hpp"
#include "detail/node_row.hpp"
#include "streak/scene/observation.hpp"

namespace streak::scene {

bool is_movable_category(std::string_view category) {
  return category != "Rooms" && category != "Furniture" && category != "Decor" &&
         category != "Appliances";
}

bool is_room_category(std::string_view category) { return category == "Rooms"; }

Result<Vocabulary> Vocabulary::from_nodes(std::vector<Node> nodes) {
  Vocabulary vocabulary;
  const auto n = static_cast<NodeIndex>(nodes.size());
  for (NodeIndex i = 0; i < n; ++i) {
    const Node& node = nodes[static_cast<std::size_t>(i)];
    if (!vocabulary.index_by_id_.emplace(node.id, i).second) {
      return make_error(ErrorCode::kValidation, "vocabulary node {}: id {} is repeated", i,
                        node.id);
    }
    if (node.initial_parent < kNoParent || node.initial_parent >= n || node.initial_parent == i) {
      return make_error(ErrorCode::kValidation, "vocabulary node {} ({}): bad initial parent {}", i,
                        node.class_name, node.initial_parent);
    }
    if (is_room_category(node.category) != (node.initial_parent == kNoParent)) {
      return make_error(ErrorCode::kValidation,
                        "vocabulary node {} ({}): rooms and only rooms lack a parent", i,
                        node.class_name);
    }
    if (node.movable) vocabulary.evaluated_.push_back(i);
  }
  vocabulary.nodes_ = std::move(nodes);
  return vocabulary;
}

std::optional<NodeIndex> Vocabulary::index_of(std::int32_t id) const {
  const auto it = index_by_id_.find(id);
  if (it == index_by_id_.end()) return std::nullopt;
  return it->second;
}

Eigen::MatrixXf Vocabulary::dynamic_mask() const {
  const Eigen::Index n = size();
  Eigen::MatrixXf mask = Eigen::MatrixXf::Zero(n, n);
  for (const NodeIndex i : evaluated_) {
    mask.row(i).setOnes();
    mask(i, i) = 0.0F;
  }
  return mask;
}

ParentVector Vocabulary::initial_state() const {
  ParentVector state(nodes_.size());
  for (std::size_t i = 0; i < nodes_.size(); ++i) state[i] = nodes_[i].initial_parent;
  return state;
}

Result<Vocabulary> load_vocabulary(const std::filesystem::path& path) {
  auto reader = detail::CsvReader::open(path);
  if (!reader) return reader.error();
  if (auto header = reader->expect_header("union_index,id,class_name,category,movable,"
                                          "initial_relation,initial_location_id,households");
      !header) {
    return header.error();
  }
  std::vector<Node> nodes;
  std::vector<std::int32_t> location_ids;
  std::vector<std::string> origins;
  while (true) {
    auto more = reader->next_row(8);
    if (!more) return more.error();
    if (!*more) break;
    auto node = detail::read_node_columns(*reader, nodes.size(), "union_index");
    if (!node) return node.error();
    auto location = reader->integer(6, "initial_location_id");
    if (!location) return location.error();
    const std::string_view relation = reader->field(5);
    if (!(relation == "NONE" && *location == -1) && !parse_relation(relation)) {
      return make_error(ErrorCode::kParse, "{}: unknown initial_relation '{}'", reader->where(),
                        relation);
    }
    nodes.push_back(std::move(*node));
    location_ids.push_back(*location);
    origins.push_back(reader->where());
  }
  std::unordered_map<std::int32_t, NodeIndex> index_by_id;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    index_by_id.emplace(nodes[i].id, static_cast<NodeIndex>(i));
  }
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    if (location_ids[i] == -1) continue;
    const auto it = index_by_id.find(location_ids[i]);
    if (it == index_by_id.end()) {
      return make_error(ErrorCode::kValidation, "{}: unknown initial_location_id {}", origins[i],
                        location_ids[i]);
    }
    nodes[i].initial_parent = it->second;
  }
  auto vocabulary = Vocabulary::from_nodes(std::move(nodes));
  if (!vocabulary) {
    return make_error(vocabulary.error().code, "{}: {}", path.string(), vocabulary.error().message);
  }
  return vocabulary;
}

}  // namespace streak::scene
