// SPDX-License-Identifier: Apache-2.0
// The fixed material of the synthetic households: the master scene (vocabulary order, default
// homes), the personas' activities and the per-household scene variants.
#pragma once

#include <cstdint>
#include <string_view>
#include <utility>
#include <vector>

namespace streak::scene::detail {

struct SceneNode {
  std::int32_t id = 0;
  std::string_view class_name;
  std::string_view category;
  std::string_view home;  // class name of the default parent; empty for rooms
  bool surface = false;   // things put here are ON it (else INSIDE)
};

// One move of an activity: offset from the activity start; target "home" means the object's home.
struct Step {
  double offset_min = 0.0;
  std::string_view object;
  std::string_view target;
};

struct Activity {
  std::string_view name;
  double mean_start_min = 0.0;
  double sd_start_min = 0.0;
  double probability = 1.0;  // optional activities happen on some days only
  std::vector<Step> steps;
};

struct Persona {
  std::string_view name;
  std::vector<Activity> activities;
};

// What a household changes in the master scene.
struct SceneVariant {
  std::vector<std::string_view> absent;  // objects the household does not have
  std::vector<std::pair<std::string_view, std::string_view>> homes;  // object -> its own home
};

inline constexpr std::int32_t kNumPersonas = 3;

const std::vector<SceneNode>& master_scene();
const Persona& persona(std::int32_t household);       // household % kNumPersonas
const SceneVariant& variant(std::int32_t household);  // household % kNumPersonas

}  // namespace streak::scene::detail
