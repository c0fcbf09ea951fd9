// SPDX-License-Identifier: Apache-2.0
// classes.json of a raw household, read with nlohmann::json (no exception leaves this file).
#include <nlohmann/json.hpp>

#include "detail/gz_file.hpp"
#include "streak/scene/raw_reader.hpp"
#include "streak/scene/vocabulary.hpp"

namespace streak::scene {

Result<RawClasses> read_raw_classes(const std::filesystem::path& path) {
  auto text = detail::read_gz_file(path);
  if (!text) return text.error();
  const nlohmann::json document = nlohmann::json::parse(*text, nullptr, /*allow_exceptions=*/false);
  if (document.is_discarded()) {
    return make_error(ErrorCode::kParse, "{}: malformed JSON", path.string());
  }
  RawClasses classes;
  try {
    const auto& records = document.at("nodes");
    for (std::size_t k = 0; k < records.size(); ++k) {
      const auto& record = records.at(k);
      Node node;
      node.id = record.at("id").get<std::int32_t>();
      node.class_name = record.at("class_name").get<std::string>();
      node.category = record.at("category").get<std::string>();
      if (node.class_name.starts_with("clothes_")) {
        classes.dropped_ids.push_back(node.id);
        continue;
      }
      node.movable = is_movable_category(node.category);
      classes.nodes.push_back(std::move(node));
    }
  } catch (const nlohmann::json::exception& e) {
    return make_error(ErrorCode::kParse, "{}: {}", path.string(), e.what());
  }
  return classes;
}

}  // namespace streak::scene
