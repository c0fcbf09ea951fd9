// SPDX-License-Identifier: Apache-2.0
// A household's own node list (nodes.csv or the raw classes.json) mapped onto the vocabulary.
#include "detail/csv_reader.hpp"
#include "detail/node_row.hpp"
#include "streak/scene/vocabulary.hpp"

namespace streak::scene {

Result<HouseholdNodes> HouseholdNodes::create(const Vocabulary& vocabulary, std::vector<Node> nodes,
                                              const std::vector<std::string>& origins) {
  HouseholdNodes household;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const auto index = vocabulary.index_of(nodes[i].id);
    if (!index) {
      return make_error(ErrorCode::kValidation, "{}: node id {} ({}) is not in the vocabulary",
                        origins[i], nodes[i].id, nodes[i].class_name);
    }
    if (!household.vocabulary_index_by_id_.emplace(nodes[i].id, *index).second) {
      return make_error(ErrorCode::kValidation, "{}: node id {} is repeated", origins[i],
                        nodes[i].id);
    }
    household.vocabulary_index_.push_back(*index);
  }
  household.nodes_ = std::move(nodes);
  return household;
}

std::optional<NodeIndex> HouseholdNodes::vocabulary_index_of(std::int32_t id) const {
  const auto it = vocabulary_index_by_id_.find(id);
  if (it == vocabulary_index_by_id_.end()) return std::nullopt;
  return it->second;
}

std::int32_t HouseholdNodes::n_movable() const {
  std::int32_t n = 0;
  for (const Node& node : nodes_) n += node.movable ? 1 : 0;
  return n;
}

Result<HouseholdNodes> load_household_nodes(const std::filesystem::path& path,
                                            const Vocabulary& vocabulary) {
  auto reader = detail::CsvReader::open(path);
  if (!reader) return reader.error();
  if (auto header = reader->expect_header("index,id,class_name,category,movable"); !header) {
    return header.error();
  }
  std::vector<Node> nodes;
  std::vector<std::string> origins;
  while (true) {
    auto more = reader->next_row(5);
    if (!more) return more.error();
    if (!*more) break;
    auto node = detail::read_node_columns(*reader, nodes.size(), "index");
    if (!node) return node.error();
    nodes.push_back(std::move(*node));
    origins.push_back(reader->where());
  }
  return HouseholdNodes::create(vocabulary, std::move(nodes), origins);
}

}  // namespace streak::scene
