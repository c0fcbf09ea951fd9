// SPDX-License-Identifier: Apache-2.0
// Test support only: a tiny synthetic dataset (2 households, 2 training days and 1 test day each,
// the embedded generator's seed) written once per test binary into a temporary directory and
// loaded through the normal loader, plus small helpers shared by the learn tests.
#pragma once

#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "streak/learn/model_mask.hpp"
#include "streak/learn/session_sample.hpp"
#include "streak/model/dynamic_mask.hpp"
#include "streak/scene/dataset.hpp"
#include "streak/scene/synthetic.hpp"

namespace streak::learn::testing {

inline std::filesystem::path fresh_temp_dir(const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::path(::testing::TempDir()) /
      ("streak_learn_" + name + "_" + std::to_string(::getpid()));  // ctest runs cases in parallel
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline scene::SyntheticConfig tiny_config() {
  scene::SyntheticConfig config;
  config.n_households = 2;
  config.n_train_days = 2;
  config.n_test_days = 1;
  return config;
}

// The tiny dataset's directory (written on first use).
inline const std::filesystem::path& tiny_dataset_dir() {
  static const std::filesystem::path dir = [] {
    const std::filesystem::path d = fresh_temp_dir("tiny_dataset");
    const Status status = scene::write_synthetic_dataset(d, tiny_config());
    EXPECT_TRUE(status.ok()) << (status.ok() ? "" : status.error().message);
    return d;
  }();
  return dir;
}

inline const scene::Dataset& tiny_dataset() {
  static const scene::Dataset dataset = [] {
    auto loaded = scene::load_dataset(tiny_dataset_dir());
    EXPECT_TRUE(loaded.ok()) << (loaded.ok() ? "" : loaded.error().message);
    return std::move(*loaded);
  }();
  return dataset;
}

inline model::DynamicMask tiny_mask() { return model_mask(tiny_dataset().vocabulary); }

// D_j of the tiny dataset's households in order.
inline std::vector<std::vector<SessionSample>> tiny_sessions() {
  std::vector<std::vector<SessionSample>> sessions;
  const auto& households = tiny_dataset().households;
  for (std::size_t j = 0; j < households.size(); ++j) {
    sessions.push_back(session_samples(households[j], static_cast<std::int32_t>(j)));
  }
  return sessions;
}

inline bool bitwise_equal(const Eigen::VectorXf& a, const Eigen::VectorXf& b) {
  return a.size() == b.size() &&
         std::memcmp(a.data(), b.data(), sizeof(float) * static_cast<std::size_t>(a.size())) == 0;
}

}  // namespace streak::learn::testing
