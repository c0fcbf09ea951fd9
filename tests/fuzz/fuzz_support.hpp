// SPDX-License-Identifier: Apache-2.0
// What the fuzz targets share: the input as a file (the readers take paths; one per process, so
// libFuzzer's -jobs/-fork workers do not collide), a check that aborts, so libFuzzer saves the
// input, when a reader accepted what it must refuse, and the tiny household the readers check
// rows against.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "streak/scene/limits.hpp"
#include "streak/scene/types.hpp"
#include "streak/scene/vocabulary.hpp"

namespace streak::fuzz {

inline void check(bool holds, const char* what) {
  if (holds) return;
  std::fprintf(stderr, "fuzz check failed: %s\n", what);
  std::abort();
}

// True if an error message names its place first (every reader's errors start with the file).
inline bool names(std::string_view message, std::string_view place) {
  return message.substr(0, place.size()) == place;
}

class InputFile {
 public:
  explicit InputFile(const char* suffix)
      : path_(std::filesystem::temp_directory_path() /
              ("streak_fuzz_" + std::to_string(::getpid()) + suffix)) {}
  ~InputFile() {
    std::error_code ec;
    std::filesystem::remove(path_, ec);
  }
  InputFile(const InputFile&) = delete;
  InputFile& operator=(const InputFile&) = delete;

  // Replaces the file's content with data.
  const std::filesystem::path& write(const std::uint8_t* data, std::size_t size) const {
    std::FILE* file = std::fopen(path_.c_str(), "wb");
    check(file != nullptr, "cannot create the input file");
    check(size == 0 || std::fwrite(data, 1, size, file) == size, "cannot write the input file");
    std::fclose(file);
    return path_;
  }

 private:
  std::filesystem::path path_;
};

// Vocabulary and household: 0 kitchen (1), 1 table (2), 2 cabinet (3), 3 mug (10), 4 plate (11);
// the household lacks the plate.
struct TinyScene {
  scene::Vocabulary vocabulary;
  scene::HouseholdNodes household;
};

inline TinyScene tiny_scene() {
  using scene::Node;
  const std::vector<Node> nodes{
      {1, "kitchen", "Rooms", false, scene::kNoParent},
      {2, "table", "Furniture", false, 0},
      {3, "cabinet", "Furniture", false, 0},
      {10, "mug", "Props", true, 2},
      {11, "plate", "Props", true, 2},
  };
  auto vocabulary = scene::Vocabulary::from_nodes(nodes);
  check(vocabulary.ok(), "tiny vocabulary");
  std::vector<Node> own(nodes.begin(), nodes.end() - 1);
  const std::vector<std::string> origins(own.size(), "tiny household");
  auto household = scene::HouseholdNodes::create(*vocabulary, std::move(own), origins);
  check(household.ok(), "tiny household");
  return TinyScene{std::move(*vocabulary), std::move(*household)};
}

// A state the assembler let through: size N, every parent an index, rooms without one.
inline void check_state(const scene::ParentVector& state, const scene::Vocabulary& vocabulary) {
  const auto n = static_cast<std::size_t>(vocabulary.size());
  check(state.size() == n, "state of N entries");
  for (std::size_t i = 0; i < n; ++i) {
    check(state[i] >= scene::kNoParent && state[i] < vocabulary.size(), "parent index in range");
    check(!vocabulary.is_room(static_cast<scene::NodeIndex>(i)) || state[i] == scene::kNoParent,
          "rooms have no parent");
  }
}

// A day the assembler let through: day times, at most one sample per grid tick, sound states.
inline void check_day(const scene::Day& day, const scene::Vocabulary& vocabulary) {
  check(scene::is_day_time(day.first_time_min) && scene::is_day_time(day.last_time_min),
        "day times in range");
  check(day.samples.size() <= static_cast<std::size_t>(scene::kMaxDayMinutes / 10.0) + 2,
        "samples bounded by the grid");
  check_state(day.first_state, vocabulary);
  for (const scene::Sample& sample : day.samples) {
    check(scene::is_day_time(sample.time_min), "sample time in range");
    check_state(sample.before, vocabulary);
    check_state(sample.after, vocabulary);
  }
}

}  // namespace streak::fuzz
