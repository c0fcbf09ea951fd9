// SPDX-License-Identifier: Apache-2.0
// Finding a dataset's form, households and vocabulary, and reading one household at a time.
#include <algorithm>
#include <charconv>
#include <unordered_map>

#include "detail/compact_form.hpp"
#include "streak/scene/dataset.hpp"
#include "streak/scene/raw_reader.hpp"

namespace streak::scene {
namespace {

namespace fs = std::filesystem;

// householdN folders of root holding `marker`, ordered by N.
std::vector<std::string> find_households(const fs::path& root, const char* marker) {
  std::vector<std::pair<std::int32_t, std::string>> found;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(root, ec)) {
    const std::string name = entry.path().filename().string();
    if (!name.starts_with("household") || !fs::exists(entry.path() / marker)) continue;
    std::int32_t number = 0;
    const char* digits = name.data() + 9;
    const auto [ptr, err] = std::from_chars(digits, name.data() + name.size(), number);
    if (err != std::errc() || ptr != name.data() + name.size()) continue;
    found.emplace_back(number, name);
  }
  std::sort(found.begin(), found.end());
  std::vector<std::string> names;
  for (auto& [number, name] : found) names.push_back(std::move(name));
  return names;
}

fs::path raw_root(const fs::path& dir) {
  return find_households(dir / "raw", "classes.json").empty() ? dir : dir / "raw";
}

// The raw vocabulary without a union file: classes.json nodes in household order, each new node
// with its parent in the household's first training graph.
Result<Vocabulary> build_raw_vocabulary(const fs::path& root,
                                        const std::vector<std::string>& households) {
  std::vector<Node> nodes;
  std::vector<std::int32_t> parent_ids;
  std::unordered_map<std::int32_t, NodeIndex> index_of;
  for (const std::string& name : households) {
    auto classes = read_raw_classes(root / name / "classes.json");
    if (!classes) return classes.error();
    auto routines = list_raw_routines(root / name / "routines_train");
    if (!routines) return routines.error();
    if (routines->empty()) {
      return make_error(ErrorCode::kValidation, "{}: no training routines",
                        (root / name / "routines_train").string());
    }
    const std::vector<Node>& household = classes->nodes;
    auto first = read_raw_routine(routines->front(), household, classes->dropped_ids);
    if (!first) return first.error();
    const SparseGraph& graph = first->graphs.front();
    for (std::size_t i = 0; i < household.size(); ++i) {
      const Node& node = household[i];
      if (!index_of.emplace(node.id, static_cast<NodeIndex>(nodes.size())).second) continue;
      nodes.push_back(node);
      parent_ids.push_back(
          graph.parent[i] < 0 ? -1 : household[static_cast<std::size_t>(graph.parent[i])].id);
    }
  }
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    nodes[i].initial_parent = parent_ids[i] < 0 ? kNoParent : index_of.at(parent_ids[i]);
  }
  return Vocabulary::from_nodes(std::move(nodes));
}

}  // namespace

const char* form_name(DatasetForm form) {
  switch (form) {
    case DatasetForm::kAuto: return "auto";
    case DatasetForm::kCompact: return "compact";
    case DatasetForm::kRaw: return "raw";
  }
  return "?";
}

Result<DatasetSource> DatasetSource::open(const fs::path& dir, DatasetForm form) {
  const bool has_compact =
      fs::exists(dir / "union_nodes.csv") && !find_households(dir, "nodes.csv").empty();
  const fs::path raw = raw_root(dir);
  const bool has_raw = !find_households(raw, "classes.json").empty();
  if (form == DatasetForm::kAuto) {
    if (!has_compact && !has_raw) {
      return make_error(ErrorCode::kIo,
                        "{}: no dataset (neither union_nodes.csv with householdN/nodes.csv nor "
                        "raw householdN/classes.json)",
                        dir.string());
    }
    form = has_compact ? DatasetForm::kCompact : DatasetForm::kRaw;
  }
  if ((form == DatasetForm::kCompact && !has_compact) || (form == DatasetForm::kRaw && !has_raw)) {
    return make_error(ErrorCode::kIo, "{}: no {} dataset here", dir.string(), form_name(form));
  }
  DatasetSource source;
  source.form_ = form;
  if (form == DatasetForm::kCompact) {
    source.root_ = dir;
    source.household_names_ = find_households(dir, "nodes.csv");
  } else {
    source.root_ = raw;
    source.household_names_ = find_households(raw, "classes.json");
  }
  fs::path union_file = dir / "union_nodes.csv";
  if (!fs::exists(union_file)) union_file = source.root_ / "union_nodes.csv";
  auto vocabulary = fs::exists(union_file)
                        ? load_vocabulary(union_file)
                        : build_raw_vocabulary(source.root_, source.household_names_);
  if (!vocabulary) return vocabulary.error();
  source.vocabulary_ = std::move(*vocabulary);
  return source;
}

Result<HouseholdNodes> DatasetSource::household_nodes(const std::string& name) const {
  if (form_ == DatasetForm::kCompact) {
    return load_household_nodes(root_ / name / "nodes.csv", vocabulary_);
  }
  const fs::path path = root_ / name / "classes.json";
  auto classes = read_raw_classes(path);
  if (!classes) return classes.error();
  std::vector<std::string> origins;
  for (const Node& node : classes->nodes) {
    origins.push_back(fmt::format("{}: node {}", path.string(), node.id));
  }
  return HouseholdNodes::create(vocabulary_, std::move(classes->nodes), origins);
}

Result<std::vector<DayLog>> DatasetSource::day_logs(const std::string& name,
                                                    const HouseholdNodes& nodes,
                                                    BadRows bad_rows) const {
  if (form_ == DatasetForm::kCompact) {
    auto days = detail::read_compact_days(root_ / name, bad_rows);
    if (!days) return days.error();
    return std::move(days->logs);
  }
  // The clothes_* ids the household leaves out: routine edges name them, and an id that is in
  // neither list is an error.
  auto classes = read_raw_classes(root_ / name / "classes.json");
  if (!classes) return classes.error();
  std::vector<DayLog> logs;
  for (const Split split : {Split::kTrain, Split::kTest}) {
    const fs::path folder =
        root_ / name / (split == Split::kTrain ? "routines_train" : "routines_test");
    auto paths = list_raw_routines(folder);
    if (!paths) return paths.error();
    for (const fs::path& path : *paths) {
      auto routine = read_raw_routine(path, nodes.nodes(), classes->dropped_ids);
      const std::string stem = path.filename().string();
      std::int32_t index = 0;
      std::from_chars(stem.data(), stem.data() + stem.size(), index);
      if (!routine) {
        // A bad day, not a bad household: with kSkip the other days still go through.
        if (bad_rows != BadRows::kSkip) return routine.error();
        DayLog day;
        day.split = split;
        day.index = index;
        day.source = path.string();
        day.unreadable = routine.error().message;
        logs.push_back(std::move(day));
        continue;
      }
      logs.push_back(raw_routine_to_day_log(*routine, nodes.nodes(), split, index, path.string()));
    }
  }
  return logs;
}

Result<std::vector<DayLog>> list_day_logs(const fs::path& dir, const std::string& household,
                                          DatasetForm form) {
  auto source = DatasetSource::open(dir, form);
  if (!source) return source.error();
  auto nodes = source->household_nodes(household);
  if (!nodes) return nodes.error();
  return source->day_logs(household, *nodes);
}

}  // namespace streak::scene
