// SPDX-License-Identifier: Apache-2.0
// reader.py's _sparsify on bit rows: Warshall's closure, then for each node the closure minus
// everything reachable through another ancestor.
#include <bit>
#include <cstdint>

#include "streak/scene/raw_reader.hpp"

namespace streak::scene {
namespace {

using Words = std::vector<std::uint64_t>;

bool test_bit(const std::uint64_t* row, std::int32_t j) {
  return ((row[j / 64] >> (j % 64)) & 1U) != 0;
}

void set_bit(std::uint64_t* row, std::int32_t j) { row[j / 64] |= std::uint64_t{1} << (j % 64); }

}  // namespace

SparseGraph sparsify(std::int32_t n_nodes, const std::vector<RawEdge>& edges) {
  const auto n = static_cast<std::size_t>(n_nodes);
  const std::size_t w = (n + 63) / 64;
  Words closure(n * w, 0);
  Words inside(n * w, 0);
  for (const RawEdge& edge : edges) {
    set_bit(&closure[static_cast<std::size_t>(edge.from) * w], edge.to);
    if (edge.relation == Relation::kInside) {
      set_bit(&inside[static_cast<std::size_t>(edge.from) * w], edge.to);
    }
  }
  // Warshall: after step k, i reaches j through intermediates among 0..k.
  for (std::int32_t k = 0; k < n_nodes; ++k) {
    const std::uint64_t* row_k = &closure[static_cast<std::size_t>(k) * w];
    for (std::size_t i = 0; i < n; ++i) {
      std::uint64_t* row_i = &closure[i * w];
      if (!test_bit(row_i, k)) continue;
      for (std::size_t word = 0; word < w; ++word) row_i[word] |= row_k[word];
    }
  }
  SparseGraph graph;
  graph.parent.assign(n, -1);
  graph.relation.assign(n, Relation::kOn);
  graph.n_parents.assign(n, 0);
  Words through(w);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint64_t* row_i = &closure[i * w];
    std::fill(through.begin(), through.end(), 0);
    for (std::int32_t k = 0; k < n_nodes; ++k) {
      if (!test_bit(row_i, k)) continue;
      const std::uint64_t* row_k = &closure[static_cast<std::size_t>(k) * w];
      for (std::size_t word = 0; word < w; ++word) through[word] |= row_k[word];
    }
    for (std::size_t word = 0; word < w; ++word) {
      std::uint64_t kept = row_i[word] & ~through[word];
      graph.n_parents[i] += std::popcount(kept);
      if (kept != 0 && graph.parent[i] < 0) {
        const auto j = static_cast<std::int32_t>(word * 64) + std::countr_zero(kept);
        graph.parent[i] = j;
        graph.relation[i] = test_bit(&inside[i * w], j) ? Relation::kInside : Relation::kOn;
      }
    }
  }
  return graph;
}

}  // namespace streak::scene
