// SPDX-License-Identifier: Apache-2.0
// The integration tests' data: a small synthetic dataset written to a directory and read back by
// the batch loader, which is what the services' output is compared with.
#pragma once

#include <filesystem>

#include "streak/scene/dataset.hpp"
#include "streak/scene/synthetic.hpp"

namespace streak::testing {

inline Result<scene::Dataset> write_synthetic(const std::filesystem::path& dir,
                                              std::int32_t n_households, std::int32_t n_train_days,
                                              std::int32_t n_test_days) {
  scene::SyntheticConfig config;
  config.n_households = n_households;
  config.n_train_days = n_train_days;
  config.n_test_days = n_test_days;
  if (auto written = scene::write_synthetic_dataset(dir, config); !written) return written.error();
  return scene::load_dataset(dir);
}

}  // namespace streak::testing
