// SPDX-License-Identifier: Apache-2.0
// The synthetic routine generator: per household, the master scene minus its variant's absent
// objects, with the variant's homes; per day, the persona's activities at noisy habitual times,
// turned into the rows of a compact event log.
#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "detail/portable_random.hpp"
#include "detail/synthetic_scene.hpp"
#include "streak/scene/synthetic.hpp"
#include "streak/scene/vocabulary.hpp"

namespace streak::scene {
namespace {

using detail::SceneNode;

// Minutes rounded to 1/100 so the files hold short, exact decimal times.
double round_time(double minutes) { return std::round(minutes * 100.0) / 100.0; }

struct HouseholdScene {
  std::vector<const SceneNode*> nodes;                          // household order
  std::unordered_map<std::string_view, std::int32_t> local_of;  // class name -> household index
  std::vector<std::int32_t> home;  // household index of the home; -1 rooms
};

HouseholdScene build_scene(std::int32_t household) {
  const detail::SceneVariant& variant = detail::variant(household);
  HouseholdScene scene;
  for (const SceneNode& node : detail::master_scene()) {
    if (std::find(variant.absent.begin(), variant.absent.end(), node.class_name) !=
        variant.absent.end()) {
      continue;
    }
    scene.local_of.emplace(node.class_name, static_cast<std::int32_t>(scene.nodes.size()));
    scene.nodes.push_back(&node);
  }
  for (const SceneNode* node : scene.nodes) {
    std::string_view home = node->home;
    for (const auto& [object, own_home] : variant.homes) {
      if (object == node->class_name) home = own_home;
    }
    scene.home.push_back(home.empty() ? -1 : scene.local_of.at(home));
  }
  return scene;
}

Relation relation_to(const SceneNode& location) {
  return location.surface ? Relation::kOn : Relation::kInside;
}

struct Move {
  double time_min = 0.0;
  std::int32_t object = 0;  // household index
  std::int32_t target = 0;  // household index
};

SyntheticDay generate_day(const HouseholdScene& scene, std::int32_t household, double shift_min,
                          detail::PortableRandom& random) {
  SyntheticDay day;
  day.first_time_min = round_time(360.0 + random.uniform(0.0, 30.0));
  day.last_time_min = round_time(1370.0 + random.uniform(0.0, 25.0));
  std::vector<Move> moves;
  for (const detail::Activity& activity : detail::persona(household).activities) {
    if (!random.chance(activity.probability)) continue;
    const double start = random.normal(activity.mean_start_min + shift_min, activity.sd_start_min);
    for (const detail::Step& step : activity.steps) {
      const double time = round_time(start + step.offset_min + random.uniform(0.0, 1.5));
      const auto object = scene.local_of.find(step.object);
      if (object == scene.local_of.end()) continue;
      const auto target =
          step.target == "home"
              ? scene.home[static_cast<std::size_t>(object->second)]
              : (scene.local_of.contains(step.target) ? scene.local_of.at(step.target) : -1);
      if (target < 0 || time <= day.first_time_min || time > day.last_time_min) continue;
      moves.push_back(Move{time, object->second, target});
    }
  }
  std::stable_sort(moves.begin(), moves.end(), [](const Move& a, const Move& b) {
    return a.time_min != b.time_min ? a.time_min < b.time_min : a.object < b.object;
  });

  // Per household node: its parent and the time of its latest row.
  struct Placement {
    std::int32_t parent = -1;
    double last_row_min = 0.0;
  };
  std::vector<Placement> placement;
  for (std::size_t i = 0; i < scene.nodes.size(); ++i) {
    placement.push_back(Placement{scene.home[i], day.first_time_min});
    if (scene.home[i] < 0) continue;
    const SceneNode& location = *scene.nodes[static_cast<std::size_t>(scene.home[i])];
    day.rows.push_back(
        Observation{day.first_time_min, scene.nodes[i]->id, relation_to(location), location.id});
  }
  for (const Move& move : moves) {
    Placement& place = placement[static_cast<std::size_t>(move.object)];
    // A move to where the object already is, or a second move at the same time, is no change.
    if (place.parent == move.target || place.last_row_min == move.time_min) continue;
    place = Placement{move.target, move.time_min};
    const SceneNode& location = *scene.nodes[static_cast<std::size_t>(move.target)];
    day.rows.push_back(Observation{move.time_min,
                                   scene.nodes[static_cast<std::size_t>(move.object)]->id,
                                   relation_to(location), location.id});
  }
  return day;
}

}  // namespace

Status validate_synthetic_config(const SyntheticConfig& config) {
  if (config.n_households < 1 || config.n_households > 100 || config.n_train_days < 1 ||
      config.n_train_days > 999 || config.n_test_days < 0 || config.n_test_days > 999) {
    return make_error(ErrorCode::kConfig,
                      "synthetic config out of range: households {} (1..100), train days {} "
                      "(1..999), test days {} (0..999)",
                      config.n_households, config.n_train_days, config.n_test_days);
  }
  return ok_status();
}

Result<SyntheticDataset> generate_synthetic_dataset(const SyntheticConfig& config) {
  if (auto valid = validate_synthetic_config(config); !valid) return valid.error();
  SyntheticDataset dataset;
  std::vector<std::int32_t> initial_parent_id(detail::master_scene().size(), -1);
  std::vector<bool> present(detail::master_scene().size(), false);
  for (std::int32_t h = 0; h < config.n_households; ++h) {
    const HouseholdScene scene = build_scene(h);
    // One stream per household, so a household does not change when more are generated.
    detail::PortableRandom random(config.seed * 0x9E3779B97F4A7C15ULL +
                                  static_cast<std::uint64_t>(h));
    const double shift_min = 20.0 * static_cast<double>(h / detail::kNumPersonas);
    SyntheticHousehold household;
    for (std::size_t i = 0; i < scene.nodes.size(); ++i) {
      const SceneNode& node = *scene.nodes[i];
      household.nodes.push_back(Node{node.id, std::string(node.class_name),
                                     std::string(node.category), is_movable_category(node.category),
                                     kNoParent});
      const auto master = static_cast<std::size_t>(&node - detail::master_scene().data());
      if (!present[master]) {
        present[master] = true;
        initial_parent_id[master] =
            scene.home[i] < 0 ? -1 : scene.nodes[static_cast<std::size_t>(scene.home[i])]->id;
      }
    }
    const std::int32_t n_days = config.n_train_days + config.n_test_days;
    for (std::int32_t d = 0; d < n_days; ++d) {
      SyntheticDay day = generate_day(scene, h, shift_min, random);
      day.split = d < config.n_train_days ? Split::kTrain : Split::kTest;
      day.index = d < config.n_train_days ? d : d - config.n_train_days;
      household.days.push_back(std::move(day));
    }
    dataset.households.push_back(std::move(household));
  }
  std::unordered_map<std::int32_t, NodeIndex> index_of;
  for (std::size_t m = 0; m < detail::master_scene().size(); ++m) {
    if (!present[m]) continue;
    const SceneNode& node = detail::master_scene()[m];
    index_of.emplace(node.id, static_cast<NodeIndex>(dataset.vocabulary.size()));
    dataset.vocabulary.push_back(Node{node.id, std::string(node.class_name),
                                      std::string(node.category),
                                      is_movable_category(node.category), kNoParent});
  }
  std::size_t v = 0;
  for (std::size_t m = 0; m < detail::master_scene().size(); ++m) {
    if (!present[m]) continue;
    if (initial_parent_id[m] >= 0)
      dataset.vocabulary[v].initial_parent = index_of.at(initial_parent_id[m]);
    ++v;
  }
  return dataset;
}

}  // namespace streak::scene
