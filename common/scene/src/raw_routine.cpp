// SPDX-License-Identifier: Apache-2.0
// One raw routine file: scanning times and edges, sparsifying each graph, checking it is an
// in-tree over the household's nodes, and turning the states into observation rows.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <optional>
#include <unordered_map>

#include "detail/gz_file.hpp"
#include "detail/json_scan.hpp"
#include "streak/scene/limits.hpp"
#include "streak/scene/raw_reader.hpp"
#include "streak/scene/vocabulary.hpp"

namespace streak::scene {
namespace {

// Node id -> local index for the household's nodes, kDropped for the clothes_* nodes it leaves out.
using IdMap = std::unordered_map<std::int32_t, std::int32_t>;
constexpr std::int32_t kDropped = -1;

// Where the scanner is, for the messages of checks that are not syntax.
struct Place {
  const std::string& file;
  std::size_t graph = 0;
  std::size_t edge = 0;
};

// An edge end as a household node: its local index, or kDropped. kValidation naming the file,
// graph, edge and id when it is missing, not an integer or not a node of classes.json.
Result<std::int32_t> edge_end(const std::optional<double>& id, std::string_view key,
                              const IdMap& local_of, const Place& place) {
  if (!id) {
    return make_error(ErrorCode::kValidation, "{}: graph {}: edge {} has no {}", place.file,
                      place.graph, place.edge, key);
  }
  // Range first: casting a double outside int32 is undefined.
  const bool integer = *id == std::floor(*id) && *id >= std::numeric_limits<std::int32_t>::min() &&
                       *id <= std::numeric_limits<std::int32_t>::max();
  const auto found = integer ? local_of.find(static_cast<std::int32_t>(*id)) : local_of.end();
  if (found == local_of.end()) {
    return make_error(ErrorCode::kValidation,
                      "{}: graph {}: edge {}: {} {} is not a node of the household (classes.json)",
                      place.file, place.graph, place.edge, key, *id);
  }
  return found->second;
}

// One edge object {from_id, relation_type, to_id}, appended to out if it is an INSIDE or ON edge
// between two kept nodes (other relations and clothes_* nodes are dropped).
Status scan_edge(detail::JsonScanner& scanner, const IdMap& local_of, const Place& place,
                 std::vector<RawEdge>& out) {
  if (auto open = scanner.expect('{'); !open) return open.error();
  std::optional<double> from;
  std::optional<double> to;
  std::string_view relation;
  if (!scanner.consume('}')) {
    while (true) {
      auto key = scanner.string();
      if (!key) return key.error();
      if (auto colon = scanner.expect(':'); !colon) return colon.error();
      if (*key == "from_id" || *key == "to_id") {
        auto value = scanner.number();
        if (!value) return value.error();
        (*key == "from_id" ? from : to) = *value;
      } else if (*key == "relation_type") {
        auto value = scanner.string();
        if (!value) return value.error();
        relation = *value;
      } else if (auto skipped = scanner.skip_value(); !skipped) {
        return skipped.error();
      }
      auto more = scanner.next_element('}');
      if (!more) return more.error();
      if (!*more) break;
    }
  }
  auto source = edge_end(from, "from_id", local_of, place);
  if (!source) return source.error();
  auto target = edge_end(to, "to_id", local_of, place);
  if (!target) return target.error();
  const auto parsed = parse_relation(relation);
  if (parsed && *source != kDropped && *target != kDropped) {
    out.push_back(RawEdge{*source, *target, *parsed});
  }
  return ok_status();
}

Status scan_edges(detail::JsonScanner& scanner, const IdMap& local_of, Place place,
                  std::vector<RawEdge>& out) {
  if (auto open = scanner.expect('['); !open) return open.error();
  if (scanner.consume(']')) return ok_status();
  for (place.edge = 0;; ++place.edge) {
    if (auto edge = scan_edge(scanner, local_of, place, out); !edge) return edge.error();
    auto more = scanner.next_element(']');
    if (!more) return more.error();
    if (!*more) return ok_status();
  }
}

// One graph object; only "edges" is read.
Status scan_graph(detail::JsonScanner& scanner, const IdMap& local_of, const Place& place,
                  std::vector<RawEdge>& out) {
  if (auto open = scanner.expect('{'); !open) return open.error();
  if (scanner.consume('}')) return ok_status();
  while (true) {
    auto key = scanner.string();
    if (!key) return key.error();
    if (auto colon = scanner.expect(':'); !colon) return colon.error();
    if (*key == "edges") {
      if (auto edges = scan_edges(scanner, local_of, place, out); !edges) return edges.error();
    } else if (auto skipped = scanner.skip_value(); !skipped) {
      return skipped.error();
    }
    auto more = scanner.next_element('}');
    if (!more) return more.error();
    if (!*more) return ok_status();
  }
}

// Counted while scanning: 256 MiB of "{}," (a 250 KB .json.gz) were 85 million empty graphs and
// 3.4 GB before the count was checked.
Status check_state_count(std::size_t count, const char* what, std::size_t limit,
                         const std::string& file) {
  if (count < limit) return ok_status();
  return make_error(ErrorCode::kValidation, "{}: more than {} {} (a day has at most {} states)",
                    file, limit, what, kMaxStatesPerDay);
}

Status scan_times(detail::JsonScanner& scanner, const std::string& file,
                  std::vector<double>& times) {
  if (auto open = scanner.expect('['); !open) return open.error();
  if (scanner.consume(']')) return ok_status();
  while (true) {
    const auto limit = static_cast<std::size_t>(kMaxStatesPerDay);
    if (auto count = check_state_count(times.size(), "times", limit, file); !count) return count;
    auto value = scanner.number();
    if (!value) return value.error();
    times.push_back(*value);
    auto more = scanner.next_element(']');
    if (!more) return more.error();
    if (!*more) return ok_status();
  }
}

Status scan_graphs(detail::JsonScanner& scanner, const IdMap& local_of, const std::string& file,
                   std::vector<std::vector<RawEdge>>& graphs) {
  if (auto open = scanner.expect('['); !open) return open.error();
  if (scanner.consume(']')) return ok_status();
  while (true) {
    const auto limit = static_cast<std::size_t>(kMaxStatesPerDay) + 1;
    if (auto count = check_state_count(graphs.size(), "graphs", limit, file); !count) return count;
    const Place place{file, graphs.size()};
    graphs.emplace_back();
    if (auto graph = scan_graph(scanner, local_of, place, graphs.back()); !graph) {
      return graph.error();
    }
    auto more = scanner.next_element(']');
    if (!more) return more.error();
    if (!*more) return ok_status();
  }
}

Status check_tree(const SparseGraph& graph, const std::vector<Node>& nodes,
                  const std::filesystem::path& path, std::size_t k) {
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const Node& node = nodes[i];
    const bool room = is_room_category(node.category);
    if (room && graph.n_parents[i] != 0) {
      return make_error(ErrorCode::kValidation, "{}: graph {}: room {} ({}) has a parent",
                        path.string(), k, node.id, node.class_name);
    }
    if (!room && graph.n_parents[i] != 1) {
      return make_error(ErrorCode::kValidation, "{}: graph {}: node {} ({}) has {} parents",
                        path.string(), k, node.id, node.class_name,
                        graph.n_parents[i] == 0 ? "no" : "two or more");
    }
  }
  return ok_status();
}

}  // namespace

Result<RawRoutine> read_raw_routine(const std::filesystem::path& path,
                                    const std::vector<Node>& nodes,
                                    const std::vector<std::int32_t>& dropped_ids) {
  auto text = detail::read_gz_file(path);
  if (!text) return text.error();
  IdMap local_of;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    local_of.emplace(nodes[i].id, static_cast<std::int32_t>(i));
  }
  for (const std::int32_t id : dropped_ids) local_of.emplace(id, kDropped);
  const std::string file = path.string();
  detail::JsonScanner scanner(file, *text);
  RawRoutine routine;
  std::vector<std::vector<RawEdge>> graph_edges;
  if (auto open = scanner.expect('{'); !open) return open.error();
  if (!scanner.consume('}')) {
    while (true) {
      auto key = scanner.string();
      if (!key) return key.error();
      if (auto colon = scanner.expect(':'); !colon) return colon.error();
      Status field = ok_status();
      if (*key == "times") {
        field = scan_times(scanner, file, routine.times);
      } else if (*key == "graphs") {
        field = scan_graphs(scanner, local_of, file, graph_edges);
      } else {
        field = scanner.skip_value();
      }
      if (!field) return field.error();
      auto more = scanner.next_element('}');
      if (!more) return more.error();
      if (!*more) break;
    }
  }
  if (routine.times.empty()) {
    return make_error(ErrorCode::kValidation, "{}: no times", path.string());
  }
  // The form's g_0..g_K for t_0..t_{K-1}: one graph more is g_K; any other count is a file cut
  // or put together wrongly, and pairing its states with the times would be a guess.
  if (graph_edges.size() != routine.times.size() + 1) {
    return make_error(ErrorCode::kValidation,
                      "{}: {} graphs for {} times (the raw form has one graph more than times)",
                      file, graph_edges.size(), routine.times.size());
  }
  for (std::size_t k = 1; k < routine.times.size(); ++k) {
    if (routine.times[k] < routine.times[k - 1]) {
      return make_error(ErrorCode::kValidation, "{}: times[{}] = {} goes backwards", path.string(),
                        k, routine.times[k]);
    }
  }
  const auto n = static_cast<std::int32_t>(nodes.size());
  for (std::size_t k = 0; k < routine.times.size(); ++k) {
    routine.graphs.push_back(sparsify(n, graph_edges[k]));
    if (auto tree = check_tree(routine.graphs.back(), nodes, path, k); !tree) {
      return tree.error();
    }
  }
  return routine;
}

DayLog raw_routine_to_day_log(const RawRoutine& routine, const std::vector<Node>& nodes,
                              Split split, std::int32_t index, std::string source) {
  DayLog day;
  day.split = split;
  day.index = index;
  day.first_time_min = routine.times.front();
  day.last_time_min = routine.times.back();
  day.source = std::move(source);
  day.origins_are_graphs = true;
  for (std::size_t k = 0; k < routine.graphs.size(); ++k) {
    const SparseGraph& graph = routine.graphs[k];
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      const std::int32_t parent = graph.parent[i];
      if (parent < 0) continue;
      if (k > 0 && routine.graphs[k - 1].parent[i] == parent &&
          routine.graphs[k - 1].relation[i] == graph.relation[i]) {
        continue;
      }
      day.observations.push_back(Observation{routine.times[k], nodes[i].id, graph.relation[i],
                                             nodes[static_cast<std::size_t>(parent)].id});
      day.origins.push_back(static_cast<std::int32_t>(k));
    }
  }
  return day;
}

Result<std::vector<std::filesystem::path>> list_raw_routines(const std::filesystem::path& dir) {
  std::error_code ec;
  std::vector<std::pair<std::int32_t, std::filesystem::path>> found;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (!name.ends_with(".json.gz")) continue;
    const std::string_view stem(name.data(), name.size() - 8);
    std::int32_t number = 0;
    const auto [ptr, err] = std::from_chars(stem.data(), stem.data() + stem.size(), number);
    if (err != std::errc() || ptr != stem.data() + stem.size()) continue;
    found.emplace_back(number, entry.path());
  }
  if (ec)
    return make_error(ErrorCode::kIo, "{}: cannot list folder: {}", dir.string(), ec.message());
  std::sort(found.begin(), found.end());
  std::vector<std::filesystem::path> paths;
  for (auto& [number, path] : found) paths.push_back(std::move(path));
  return paths;
}

}  // namespace streak::scene
