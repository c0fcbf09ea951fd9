// SPDX-License-Identifier: Apache-2.0
// Writing a generated synthetic dataset in the compact layout. days.csv's counts come from
// running each day through the same DayAssembler the loader uses.
#include <fstream>
#include <set>

#include "streak/scene/day_log.hpp"
#include "streak/scene/event_log.hpp"
#include "streak/scene/synthetic.hpp"
#include "streak/scene/vocabulary.hpp"

namespace streak::scene {
namespace {

namespace fs = std::filesystem;

Status write_file(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  if (!out) return make_error(ErrorCode::kIo, "{}: cannot write file", path.string());
  return ok_status();
}

std::string union_csv(const SyntheticDataset& dataset) {
  std::string text =
      "union_index,id,class_name,category,movable,initial_relation,initial_location_id,"
      "households\n";
  for (std::size_t i = 0; i < dataset.vocabulary.size(); ++i) {
    const Node& node = dataset.vocabulary[i];
    std::string households;
    for (std::size_t h = 0; h < dataset.households.size(); ++h) {
      for (const Node& own : dataset.households[h].nodes) {
        if (own.id != node.id) continue;
        households += fmt::format("{}{}", households.empty() ? "" : ";", h);
      }
    }
    std::string relation = "NONE";
    std::int32_t location = -1;
    if (node.initial_parent != kNoParent) {
      const Node& parent = dataset.vocabulary[static_cast<std::size_t>(node.initial_parent)];
      location = parent.id;
      // The first household holding the node states the relation in its first row.
      for (const SyntheticHousehold& household : dataset.households) {
        if (household.days.empty()) continue;
        for (const Observation& row : household.days.front().rows) {
          if (row.object_id == node.id && row.location_id == location) {
            relation = std::string(relation_name(row.relation));
          }
        }
        if (relation != "NONE") break;
      }
    }
    text += fmt::format("{},{},{},{},{},{},{},{}\n", i, node.id, node.class_name, node.category,
                        node.movable ? 1 : 0, relation, location, households);
  }
  return text;
}

std::string nodes_csv(const SyntheticHousehold& household) {
  std::string text = "index,id,class_name,category,movable\n";
  for (std::size_t i = 0; i < household.nodes.size(); ++i) {
    const Node& node = household.nodes[i];
    text += fmt::format("{},{},{},{},{}\n", i, node.id, node.class_name, node.category,
                        node.movable ? 1 : 0);
  }
  return text;
}

std::string log_csv(const SyntheticDay& day) {
  std::string text = std::string(kEventLogHeader) + "\n";
  for (const Observation& row : day.rows) {
    text += fmt::format("{},{},{},{}\n", row.time_min, row.object_id, relation_name(row.relation),
                        row.location_id);
  }
  return text;
}

// One days.csv row; the sample count is the assembler's.
Result<std::string> day_record(const SyntheticDay& day, const Vocabulary& vocabulary,
                               const HouseholdNodes& nodes) {
  DayLog log;
  log.split = day.split;
  log.index = day.index;
  log.first_time_min = day.first_time_min;
  log.last_time_min = day.last_time_min;
  log.observations = day.rows;
  log.source = fmt::format("synthetic {} day {}", split_name(day.split), day.index);
  auto assembled = assemble_day(log, vocabulary, nodes);
  if (!assembled) return assembled.error();
  std::set<double> times;
  std::set<std::int32_t> moved;
  for (const Observation& row : day.rows) {
    times.insert(row.time_min);
    if (row.time_min > day.first_time_min) moved.insert(row.object_id);
  }
  const std::size_t n_states = times.size() + (day.last_time_min > *times.rbegin() ? 1 : 0);
  return fmt::format("{},{:03d},{},{},{},{},{},{}\n", split_name(day.split), day.index,
                     day.first_time_min, day.last_time_min, n_states, assembled->samples.size(),
                     assembled->n_moves, moved.size());
}

}  // namespace

Status write_synthetic_dataset(const fs::path& dir, const SyntheticConfig& config) {
  auto dataset = generate_synthetic_dataset(config);
  if (!dataset) return dataset.error();
  auto vocabulary = Vocabulary::from_nodes(dataset->vocabulary);
  if (!vocabulary) return vocabulary.error();
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return make_error(ErrorCode::kIo, "{}: cannot create: {}", dir.string(), ec.message());
  if (auto written = write_file(dir / "union_nodes.csv", union_csv(*dataset)); !written) {
    return written;
  }
  for (std::size_t h = 0; h < dataset->households.size(); ++h) {
    const SyntheticHousehold& household = dataset->households[h];
    const fs::path folder = dir / fmt::format("household{}", h);
    for (const char* split : {"train", "test"}) {
      fs::create_directories(folder / split, ec);
      if (ec) {
        return make_error(ErrorCode::kIo, "{}: cannot create: {}", (folder / split).string(),
                          ec.message());
      }
    }
    auto nodes = HouseholdNodes::create(*vocabulary, household.nodes,
                                        std::vector<std::string>(household.nodes.size()));
    if (!nodes) return nodes.error();
    std::string days = std::string(kDaysHeader) + "\n";
    for (const SyntheticDay& day : household.days) {
      auto record = day_record(day, *vocabulary, *nodes);
      if (!record) return record.error();
      days += *record;
      const fs::path log = folder / split_name(day.split) / fmt::format("{:03d}.csv", day.index);
      if (auto written = write_file(log, log_csv(day)); !written) return written;
    }
    if (auto written = write_file(folder / "nodes.csv", nodes_csv(household)); !written) {
      return written;
    }
    if (auto written = write_file(folder / "days.csv", days); !written) return written;
  }
  return ok_status();
}

}  // namespace streak::scene
