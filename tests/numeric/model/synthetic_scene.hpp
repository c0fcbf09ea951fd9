// SPDX-License-Identifier: Apache-2.0
// Test and benchmark support only: a synthetic HOMER-like household over N nodes (a few rooms
// as roots, furniture and appliances under rooms, movable objects on furniture or rooms) and
// random samples of it, so the model's tests and benchmarks need no dataset. With N = 108 it has
// 6 rooms, 31 fixed nodes and 77 movable ones, the shape of HOMER's union vocabulary.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "streak/scene/types.hpp"

namespace streak::model::testing {

struct SyntheticScene {
  std::int32_t n_nodes = 0;
  std::vector<bool> movable;          // N
  std::vector<std::int32_t> rooms;    // roots
  std::vector<std::int32_t> fixed;    // non-room, non-movable nodes (furniture, appliances)
  std::vector<std::int32_t> objects;  // movable nodes

  // Rooms are roots, fixed nodes sit in a room, objects on a room or a fixed node.
  scene::ParentVector random_state(std::mt19937_64& rng) const {
    scene::ParentVector parents(static_cast<std::size_t>(n_nodes), scene::kNoParent);
    for (const std::int32_t node : fixed)
      parents[static_cast<std::size_t>(node)] = pick(rooms, rng);
    for (const std::int32_t node : objects)
      parents[static_cast<std::size_t>(node)] = random_place(rng);
    return parents;
  }
  // state with n_moves random objects moved to a random place (maybe their own).
  scene::ParentVector moved(scene::ParentVector state, int n_moves, std::mt19937_64& rng) const {
    for (int k = 0; k < n_moves; ++k) {
      state[static_cast<std::size_t>(pick(objects, rng))] = random_place(rng);
    }
    return state;
  }
  scene::Sample random_sample(std::mt19937_64& rng) const {
    scene::Sample sample;
    sample.before = random_state(rng);
    sample.after = moved(sample.before, 3, rng);
    sample.time_min = 360.0 + 10.0 * static_cast<double>(rng() % 108);
    return sample;
  }

 private:
  std::int32_t random_place(std::mt19937_64& rng) const {
    return (rng() % 4 == 0) ? pick(rooms, rng) : pick(fixed.empty() ? rooms : fixed, rng);
  }
  static std::int32_t pick(const std::vector<std::int32_t>& from, std::mt19937_64& rng) {
    return from[static_cast<std::size_t>(rng() % from.size())];
  }
};

// Roles are assigned to shuffled node indices, so evaluated rows are not one contiguous block.
inline SyntheticScene make_synthetic_scene(std::int32_t n_nodes, std::uint64_t seed) {
  SyntheticScene scene;
  scene.n_nodes = n_nodes;
  const std::int32_t n_rooms = std::max(1, n_nodes / 18);
  const std::int32_t n_fixed_total = std::max(n_rooms + 1, (n_nodes * 31 + 54) / 108);
  std::vector<std::int32_t> order(static_cast<std::size_t>(n_nodes));
  std::iota(order.begin(), order.end(), 0);
  std::mt19937_64 rng(seed);
  for (std::size_t k = order.size(); k > 1; --k) std::swap(order[k - 1], order[rng() % k]);
  scene.movable.assign(static_cast<std::size_t>(n_nodes), false);
  for (std::int32_t k = 0; k < n_nodes; ++k) {
    const std::int32_t node = order[static_cast<std::size_t>(k)];
    if (k < n_rooms) {
      scene.rooms.push_back(node);
    } else if (k < n_fixed_total) {
      scene.fixed.push_back(node);
    } else {
      scene.objects.push_back(node);
      scene.movable[static_cast<std::size_t>(node)] = true;
    }
  }
  return scene;
}

// Soft edges like a rollout's: each non-root row a random distribution over the other nodes.
template <class Scalar>
Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic> random_soft_edges(const SyntheticScene& scene,
                                                                        std::mt19937_64& rng) {
  const Eigen::Index n = scene.n_nodes;
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic> edges =
      Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>::Zero(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    if (std::find(scene.rooms.begin(), scene.rooms.end(), i) != scene.rooms.end()) continue;
    for (Eigen::Index j = 0; j < n; ++j) {
      if (j != i) edges(i, j) = static_cast<Scalar>(std::pow(uniform(rng), 4.0));
    }
    edges.row(i) /= edges.row(i).sum();
  }
  return edges;
}

}  // namespace streak::model::testing
