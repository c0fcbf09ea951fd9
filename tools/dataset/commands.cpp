// SPDX-License-Identifier: Apache-2.0
// streak-dataset's subcommands on top of streak_scene.
#include "commands.hpp"

#include <cstdio>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace streak::tools {
namespace {

struct HouseholdStats {
  std::string name;
  std::int32_t n_nodes = 0;
  std::int32_t n_movable = 0;
  std::size_t n_train_days = 0;
  std::size_t n_train_samples = 0;
  std::size_t n_test_days = 0;
  std::size_t n_test_samples = 0;
  std::int64_t n_moves = 0;
};

HouseholdStats stats_of(const scene::Household& household) {
  HouseholdStats stats;
  stats.name = household.name;
  stats.n_nodes = household.nodes.size();
  stats.n_movable = household.nodes.n_movable();
  stats.n_train_days = household.train.size();
  stats.n_test_days = household.test.size();
  for (const auto* days : {&household.train, &household.test}) {
    for (const scene::Day& day : *days) {
      (days == &household.train ? stats.n_train_samples : stats.n_test_samples) +=
          day.samples.size();
      stats.n_moves += day.n_moves;
    }
  }
  return stats;
}

}  // namespace

Status run_stats(const std::string& dir, scene::DatasetForm form, bool json) {
  auto dataset = scene::load_dataset(dir, scene::LoadOptions{form, scene::kDefaultDtMin});
  if (!dataset) return dataset.error();
  nlohmann::json out;
  out["form"] = scene::form_name(dataset->form);
  out["vocabulary_nodes"] = dataset->vocabulary.size();
  out["households"] = nlohmann::json::array();
  if (!json) {
    fmt::print("form {}, vocabulary {} nodes\n", scene::form_name(dataset->form),
               dataset->vocabulary.size());
    fmt::print("{:<12} {:>6} {:>8} {:>11} {:>14} {:>10} {:>13} {:>6}\n", "household", "nodes",
               "movable", "train_days", "train_samples", "test_days", "test_samples", "moves");
  }
  for (const scene::Household& household : dataset->households) {
    const HouseholdStats s = stats_of(household);
    if (json) {
      out["households"].push_back({{"name", s.name},
                                   {"nodes", s.n_nodes},
                                   {"movable", s.n_movable},
                                   {"train_days", s.n_train_days},
                                   {"train_samples", s.n_train_samples},
                                   {"test_days", s.n_test_days},
                                   {"test_samples", s.n_test_samples},
                                   {"moves", s.n_moves}});
    } else {
      fmt::print("{:<12} {:>6} {:>8} {:>11} {:>14} {:>10} {:>13} {:>6}\n", s.name, s.n_nodes,
                 s.n_movable, s.n_train_days, s.n_train_samples, s.n_test_days, s.n_test_samples,
                 s.n_moves);
    }
  }
  if (json) fmt::print("{}\n", out.dump(2));
  return ok_status();
}

Status run_validate(const std::string& dir, scene::DatasetForm form) {
  auto dataset = scene::load_dataset(dir, scene::LoadOptions{form, scene::kDefaultDtMin});
  if (!dataset) return dataset.error();
  fmt::print("OK: {} form, {} households, vocabulary {} nodes\n", scene::form_name(dataset->form),
             dataset->households.size(), dataset->vocabulary.size());
  return ok_status();
}

Status run_synth(const std::string& dir, const scene::SyntheticConfig& config) {
  if (auto written = scene::write_synthetic_dataset(dir, config); !written) return written;
  fmt::print("wrote {} synthetic households to {}\n", config.n_households, dir);
  return ok_status();
}

}  // namespace streak::tools
