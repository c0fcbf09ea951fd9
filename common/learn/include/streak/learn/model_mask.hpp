// SPDX-License-Identifier: Apache-2.0
// The GTM's dynamic mask of a vocabulary (algorithm.md section 1): movable nodes may move to any
// other node. One definition for the experiment runner and the services.
#pragma once

#include "streak/model/dynamic_mask.hpp"
#include "streak/scene/vocabulary.hpp"

namespace streak::learn {

inline model::DynamicMask model_mask(const scene::Vocabulary& vocabulary) {
  std::vector<bool> movable;
  for (const scene::Node& node : vocabulary.nodes()) movable.push_back(node.movable);
  return model::DynamicMask::from_movable(movable);
}

}  // namespace streak::learn
