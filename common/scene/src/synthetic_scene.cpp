// SPDX-License-Identifier: Apache-2.0
// Tables of the synthetic scene and personas. Times are minutes since midnight.
#include "detail/synthetic_scene.hpp"

namespace streak::scene::detail {

const std::vector<SceneNode>& master_scene() {
  static const std::vector<SceneNode> nodes{
      {1, "kitchen", "Rooms", "", false},
      {2, "living_room", "Rooms", "", false},
      {3, "bedroom", "Rooms", "", false},
      {4, "bathroom", "Rooms", "", false},
      {5, "outside", "Rooms", "", false},
      {11, "kitchen_cabinet", "Furniture", "kitchen", false},
      {12, "kitchen_table", "Furniture", "kitchen", true},
      {13, "sink", "Furniture", "kitchen", false},
      {14, "fridge", "Appliances", "kitchen", false},
      {15, "coffee_table", "Furniture", "living_room", true},
      {16, "sofa", "Furniture", "living_room", true},
      {17, "bookshelf", "Furniture", "living_room", true},
      {18, "hook_rack", "Furniture", "living_room", true},
      {19, "nightstand", "Furniture", "bedroom", true},
      {20, "desk", "Furniture", "bedroom", true},
      {21, "bathroom_counter", "Furniture", "bathroom", true},
      {22, "bathroom_cabinet", "Furniture", "bathroom", false},
      {101, "mug", "Props", "kitchen_cabinet", false},
      {102, "plate", "Props", "kitchen_cabinet", false},
      {103, "bowl", "Props", "kitchen_cabinet", false},
      {104, "spoon", "Props", "kitchen_cabinet", false},
      {105, "keys", "Props", "hook_rack", false},
      {106, "bag", "Props", "hook_rack", false},
      {107, "wallet", "Props", "nightstand", false},
      {108, "book", "Props", "bookshelf", false},
      {109, "glasses", "Props", "nightstand", false},
      {110, "phone", "Electronics", "nightstand", false},
      {111, "towel", "Props", "bathroom_cabinet", false},
      {112, "laptop", "Electronics", "desk", false},
      {113, "remote_control", "Electronics", "coffee_table", false},
      {114, "water_bottle", "Props", "fridge", false},
      {115, "newspaper", "Props", "coffee_table", false},
      {116, "toothbrush", "Props", "bathroom_counter", false},
  };
  return nodes;
}

// One activity per block reads better than one field per line.
// clang-format off
const Persona& persona(std::int32_t household) {
  static const std::vector<Persona> personas{
      {"commuter",
       {
           {"shower", 400, 10, 0.9, {{0, "towel", "bathroom_counter"}, {20, "towel", "home"}}},
           {"breakfast", 450, 10, 1.0,
            {{0, "mug", "kitchen_table"}, {1, "plate", "kitchen_table"},
             {2, "spoon", "kitchen_table"}, {25, "mug", "sink"}, {26, "plate", "sink"},
             {27, "spoon", "sink"}}},
           {"leave_home", 495, 8, 1.0,
            {{0, "phone", "outside"}, {1, "wallet", "outside"}, {2, "keys", "outside"},
             {2, "bag", "outside"}}},
           {"come_home", 1065, 20, 1.0,
            {{0, "keys", "home"}, {1, "bag", "home"}, {2, "wallet", "home"},
             {3, "phone", "coffee_table"}}},
           {"dishes", 1095, 15, 0.8,
            {{0, "mug", "home"}, {1, "plate", "home"}, {2, "spoon", "home"}}},
           {"tv", 1200, 20, 0.6,
            {{0, "remote_control", "sofa"}, {70, "remote_control", "home"}}},
           {"reading", 1290, 15, 0.8,
            {{0, "book", "nightstand"}, {1, "glasses", "nightstand"}, {2, "phone", "home"}}},
       }},
      {"home_worker",
       {
           {"breakfast", 510, 15, 1.0,
            {{0, "bowl", "kitchen_table"}, {1, "spoon", "kitchen_table"},
             {2, "mug", "kitchen_table"}, {30, "bowl", "sink"}, {31, "spoon", "sink"}}},
           {"work", 555, 10, 0.9,
            {{0, "laptop", "kitchen_table"}, {1, "phone", "kitchen_table"},
             {480, "laptop", "home"}, {481, "mug", "sink"}}},
           {"lunch", 750, 15, 1.0,
            {{0, "plate", "kitchen_table"}, {1, "water_bottle", "kitchen_table"},
             {30, "plate", "sink"}, {31, "water_bottle", "home"}}},
           {"walk", 1050, 25, 0.7,
            {{0, "keys", "outside"}, {1, "water_bottle", "outside"}, {60, "keys", "home"},
             {61, "water_bottle", "sink"}}},
           {"tv", 1230, 15, 0.9,
            {{0, "remote_control", "sofa"}, {1, "newspaper", "sofa"},
             {60, "remote_control", "home"}}},
           {"reading", 1320, 10, 0.7, {{0, "book", "sofa"}, {40, "book", "home"}}},
       }},
      {"late_riser",
       {
           {"breakfast", 580, 20, 1.0,
            {{0, "bowl", "kitchen_table"}, {1, "spoon", "kitchen_table"},
             {20, "bowl", "sink"}, {21, "spoon", "sink"}}},
           {"teeth", 610, 15, 0.9,
            {{0, "toothbrush", "bathroom_cabinet"}, {5, "toothbrush", "home"}}},
           {"leave_home", 640, 15, 1.0,
            {{0, "laptop", "bag"}, {1, "water_bottle", "bag"}, {2, "bag", "outside"},
             {3, "keys", "outside"}, {3, "phone", "outside"}}},
           {"come_home", 1140, 30, 1.0,
            {{0, "bag", "home"}, {1, "keys", "home"}, {2, "laptop", "desk"},
             {3, "water_bottle", "sink"}, {4, "phone", "nightstand"}}},
           {"dinner", 1200, 20, 0.8,
            {{0, "plate", "coffee_table"}, {1, "mug", "coffee_table"}, {40, "plate", "sink"},
             {41, "mug", "sink"}}},
           {"reading", 1335, 15, 0.9,
            {{0, "book", "nightstand"}, {1, "glasses", "nightstand"}}},
       }},
  };
  return personas[static_cast<std::size_t>(household % kNumPersonas)];
}
// clang-format on

const SceneVariant& variant(std::int32_t household) {
  static const std::vector<SceneVariant> variants{
      {{"laptop", "newspaper", "toothbrush", "water_bottle"}, {}},
      {{"bag", "wallet", "glasses", "toothbrush"},
       {{"mug", "kitchen_table"}, {"book", "nightstand"}, {"phone", "desk"}}},
      {{"wallet", "newspaper", "remote_control", "towel"},
       {{"keys", "desk"}, {"bag", "desk"}, {"book", "desk"}}},
  };
  return variants[static_cast<std::size_t>(household % kNumPersonas)];
}

}  // namespace streak::scene::detail
