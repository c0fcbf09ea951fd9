// SPDX-License-Identifier: Apache-2.0
// The raw generator output (README form (a)): classes.json and routines_*/NNN.json.gz. Nodes
// whose class starts with "clothes_" are dropped, only INSIDE/ON edges among the kept nodes
// count, and each graph is sparsified exactly like reader.py's _sparsify. A day becomes the same
// observation rows as the compact form (state k = graphs[k] in force from times[k], the last graph
// g_K ignored), so both forms go through the same DayAssembler.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "streak/core/result.hpp"
#include "streak/scene/day_log.hpp"
#include "streak/scene/types.hpp"

namespace streak::scene {

// An INSIDE or ON edge between two kept nodes, by household (local) index.
struct RawEdge {
  std::int32_t from = 0;
  std::int32_t to = 0;
  Relation relation = Relation::kInside;
};

// One sparsified graph over n household nodes.
struct SparseGraph {
  std::vector<std::int32_t> parent;     // local index of the kept parent, -1 if none
  std::vector<Relation> relation;       // INSIDE if an INSIDE edge leads to the parent, else ON
  std::vector<std::int32_t> n_parents;  // kept parents (1 in a tree; 0 for rooms)
};

// reader.py's _sparsify: take the transitive closure C of the edges and keep i -> j iff C(i, j)
// and there is no k with C(i, k) and C(k, j), i.e. the most specific container of each node.
SparseGraph sparsify(std::int32_t n_nodes, const std::vector<RawEdge>& edges);

// classes.json: its nodes in order without clothes_* nodes (movable by is_movable_category,
// initial_parent kNoParent), and the ids of the clothes_* nodes left out, which routine edges
// still name. Errors name the file.
struct RawClasses {
  std::vector<Node> nodes;
  std::vector<std::int32_t> dropped_ids;
};
Result<RawClasses> read_raw_classes(const std::filesystem::path& path);

// One routine file: times t_0..t_{K-1} and the sparsified graphs g_0..g_{K-1} (g_K is read but
// dropped). nodes is the household's node list (household order), dropped_ids the classes.json
// ids it leaves out. Errors name the file and, where one is at fault, the graph index: a graph
// count other than the form's len(times) + 1; an edge whose from_id or to_id is missing or is
// neither in nodes nor in dropped_ids; a non-room node with no parent or two, a room with one.
struct RawRoutine {
  std::vector<double> times;
  std::vector<SparseGraph> graphs;
};
Result<RawRoutine> read_raw_routine(const std::filesystem::path& path,
                                    const std::vector<Node>& nodes,
                                    const std::vector<std::int32_t>& dropped_ids);

// The routine as observation rows: at times[0] a row for every non-room node, later a row for
// each node whose parent or relation changed, each time in node order. The compact HOMER logs
// were written the same way (a relation change alone, e.g. INSIDE to ON the same cabinet, gives
// a row there too), so both forms give identical rows; the parent vector does not change.
DayLog raw_routine_to_day_log(const RawRoutine& routine, const std::vector<Node>& nodes,
                              Split split, std::int32_t index, std::string source);

// The routine files NNN.json.gz of a folder, ordered by NNN.
Result<std::vector<std::filesystem::path>> list_raw_routines(const std::filesystem::path& dir);

}  // namespace streak::scene
