// SPDX-License-Identifier: Apache-2.0
// Shared test material: a scratch folder removed at the end of each test, and a tiny hand-made
// scene (a kitchen with a table and a cabinet, a mug and a plate, plus a vocabulary-only cup that
// the household lacks).
#pragma once

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "streak/scene/vocabulary.hpp"

namespace streak::scene::testing {

class ScratchDir {
 public:
  ScratchDir() {
    static std::atomic<int> counter{0};
    path_ = std::filesystem::temp_directory_path() /
            ("streak_scene_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path write(const std::string& name, const std::string& text) const {
    const auto file = path_ / name;
    std::filesystem::create_directories(file.parent_path());
    std::ofstream(file, std::ios::binary) << text;
    return file;
  }

 private:
  std::filesystem::path path_;
};

// Vocabulary: 0 kitchen (1), 1 table (2), 2 cabinet (3), 3 mug (10), 4 plate (11), 5 cup (12).
// The household has all but the cup, which sits in the cabinet forever.
inline Vocabulary tiny_vocabulary() {
  std::vector<Node> nodes{
      {1, "kitchen", "Rooms", false, kNoParent}, {2, "table", "Furniture", false, 0},
      {3, "cabinet", "Furniture", false, 0},     {10, "mug", "Props", true, 2},
      {11, "plate", "Props", true, 2},           {12, "cup", "Props", true, 2},
  };
  auto vocabulary = Vocabulary::from_nodes(std::move(nodes));
  EXPECT_TRUE(vocabulary.ok());
  return *vocabulary;
}

inline HouseholdNodes tiny_household(const Vocabulary& vocabulary) {
  std::vector<Node> nodes(vocabulary.nodes().begin(), vocabulary.nodes().begin() + 5);
  auto household = HouseholdNodes::create(vocabulary, nodes, std::vector<std::string>(5));
  EXPECT_TRUE(household.ok());
  return *household;
}

// First rows of the tiny household at time t: table and cabinet in the kitchen, mug and plate in
// the cabinet.
inline std::string tiny_first_rows(const std::string& t) {
  return t + ",2,INSIDE,1\n" + t + ",3,INSIDE,1\n" + t + ",10,INSIDE,3\n" + t + ",11,INSIDE,3\n";
}

}  // namespace streak::scene::testing
