// SPDX-License-Identifier: Apache-2.0
// The node columns both node lists share (see detail/node_row.hpp).
#include "detail/node_row.hpp"

namespace streak::scene::detail {

Result<Node> read_node_columns(const CsvReader& reader, std::size_t expected_index,
                               std::string_view index_column) {
  auto index = reader.integer(0, index_column);
  auto id = reader.integer(1, "id");
  auto movable = reader.integer(4, "movable");
  for (const auto* field : {&index, &id, &movable}) {
    if (!*field) return field->error();
  }
  if (*index != static_cast<std::int32_t>(expected_index)) {
    return make_error(ErrorCode::kValidation, "{}: {} {} out of order, expected {}", reader.where(),
                      index_column, *index, expected_index);
  }
  Node node;
  node.id = *id;
  node.class_name = std::string(reader.field(2));
  node.category = std::string(reader.field(3));
  node.movable = *movable != 0;
  return node;
}

}  // namespace streak::scene::detail
