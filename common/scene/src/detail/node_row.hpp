// SPDX-License-Identifier: Apache-2.0
// The five leading columns that nodes.csv and union_nodes.csv share:
// index (or union_index), id, class_name, category, movable.
#pragma once

#include <string_view>

#include "detail/csv_reader.hpp"
#include "streak/scene/vocabulary.hpp"

namespace streak::scene::detail {

// The current row's node; kParse for a non-numeric field, kValidation when the index column is
// not expected_index (rows must be in index order). index_column names that column in errors.
Result<Node> read_node_columns(const CsvReader& reader, std::size_t expected_index,
                               std::string_view index_column);

}  // namespace streak::scene::detail
