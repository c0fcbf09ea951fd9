// SPDX-License-Identifier: Apache-2.0
// Strategy settings, dataset fingerprints and the resume compatibility check (see settings.hpp).
#include "settings.hpp"

#include <bit>
#include <cstring>

#include <fmt/format.h>

namespace streak::experiment {
namespace {

class Fnv1a {
 public:
  void add_bytes(const void* data, std::size_t n) {
    const auto* bytes = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) {
      hash_ ^= bytes[i];
      hash_ *= 0x100000001b3ULL;
    }
  }
  template <class T>
  void add(const T& value) {
    add_bytes(&value, sizeof(T));
  }
  void add_parents(const scene::ParentVector& parents) {
    add(static_cast<std::uint64_t>(parents.size()));
    add_bytes(parents.data(), parents.size() * sizeof(scene::NodeIndex));
  }
  std::string hex() const { return fmt::format("{:016x}", hash_); }

 private:
  std::uint64_t hash_ = 0xcbf29ce484222325ULL;
};

void add_days(Fnv1a& fnv, const std::vector<scene::Day>& days) {
  fnv.add(static_cast<std::uint64_t>(days.size()));
  for (const scene::Day& day : days) {
    fnv.add(static_cast<std::uint64_t>(day.samples.size()));
    for (const scene::Sample& sample : day.samples) {
      fnv.add(std::bit_cast<std::uint64_t>(sample.time_min));
      fnv.add_parents(sample.before);
      fnv.add_parents(sample.after);
    }
  }
}

// The decision rule beyond the paper's (so that the settings of earlier runs stay equal), and
// the move ratios also scored.
void add_rule_settings(const RunOptions& options, nlohmann::json& doc) {
  if (options.rule.move_ratio != 1.0) doc["move_ratio"] = options.rule.move_ratio;
  if (!options.sweep_ratios.empty()) doc["sweep_ratios"] = options.sweep_ratios;
}

}  // namespace

std::string household_fingerprint(const scene::Household& household) {
  Fnv1a fnv;
  add_days(fnv, household.train);
  add_days(fnv, household.test);
  return fnv.hex();
}

std::string vocabulary_fingerprint(const scene::Vocabulary& vocabulary) {
  Fnv1a fnv;
  for (const scene::Node& node : vocabulary.nodes()) {
    fnv.add(node.id);
    fnv.add_bytes(node.category.data(), node.category.size());
    fnv.add(node.initial_parent);
    fnv.add(static_cast<std::uint8_t>(node.movable));
  }
  return fnv.hex();
}

Result<learn::StrategyConfig> strategy_config(const RunOptions& options,
                                              const std::string& preset) {
  auto config = learn::strategy_preset(preset);
  if (!config) return config.error();
  config->n_epochs = options.n_epochs;
  config->seed = options.seed;
  learn::apply_overrides(options.overrides, *config);
  return config;
}

nlohmann::json strategy_settings(const std::string& preset, const learn::StrategyConfig& config,
                                 const RunOptions& options, const scene::Dataset& dataset,
                                 const std::vector<std::int32_t>& session_households) {
  nlohmann::json sessions = nlohmann::json::array();
  for (const std::int32_t h : session_households) {
    const scene::Household& household = dataset.households[static_cast<std::size_t>(h)];
    sessions.push_back(
        {{"household", household.name}, {"fingerprint", household_fingerprint(household)}});
  }
  nlohmann::json doc{{"strategy", preset},
                     {"learner", learn::strategy_name(config.strategy)},
                     {"n_epochs", config.n_epochs},
                     {"seed", config.seed},
                     {"learning_rate", config.adam.learning_rate},
                     {"batch_size", 1},
                     {"threshold", options.rule.threshold},
                     {"n_lookahead", scene::kMaxLookahead},
                     {"n_nodes", dataset.vocabulary.size()},
                     {"vocabulary", vocabulary_fingerprint(dataset.vocabulary)},
                     {"sessions", sessions}};
  add_rule_settings(options, doc);
  if (config.strategy != learn::Strategy::kJoint) doc["reset_adam"] = config.reset_adam;
  if (options.start_session > 0) doc["start_session"] = options.start_session;
  if (config.strategy == learn::Strategy::kStreak) {
    doc["lambda"] = config.consolidation.lambda;
    doc["fisher_mode"] = learn::fisher_mode_name(config.consolidation.fisher_mode);
    if (config.consolidation.fisher_mode == learn::FisherMode::kOnline) {
      doc["gamma"] = config.consolidation.gamma;
    }
    doc["fisher_data"] = learn::fisher_data_name(config.consolidation.fisher_data);
    // Only when set, so the runs made before the option existed still resume.
    if (config.consolidation.fisher_scale != learn::FisherScale::kRaw) {
      doc["fisher_scale"] = learn::fisher_scale_name(config.consolidation.fisher_scale);
    }
    doc["beta"] = config.buffer.beta;
    doc["buffer_rule"] = learn::buffer_rule_name(config.buffer.rule);
    if (config.buffer.rule == learn::BufferRule::kGeometric) {
      doc["geometric_keep"] = config.buffer.geometric_keep;
    }
    doc["selection"] = learn::selection_rule_name(config.buffer.selection);
    doc["replay_placement"] = learn::replay_placement_name(config.replay.placement);
    doc["replay_weighting"] = learn::replay_weighting_name(config.replay.weighting);
    if (config.replay.distill > 0.0) doc["replay_distill"] = config.replay.distill;
  }
  if (config.strategy == learn::Strategy::kJoint) {
    doc["joint_shuffle"] = learn::joint_shuffle_name(config.joint_shuffle);
  }
  return doc;
}

std::string settings_mismatch(const nlohmann::json& stored, const nlohmann::json& wanted,
                              std::int32_t n_completed) {
  std::string differences;
  auto add = [&](const std::string& line) { differences += "\n  " + line; };
  for (const auto& [key, value] : wanted.items()) {
    if (key == "sessions") continue;
    if (!stored.contains(key)) {
      add(fmt::format("{}: not set by the earlier run, now {}", key, value.dump()));
    } else if (stored.at(key) != value) {
      add(fmt::format("{}: earlier {}, now {}", key, stored.at(key).dump(), value.dump()));
    }
  }
  for (const auto& [key, value] : stored.items()) {
    if (key != "sessions" && !wanted.contains(key)) {
      add(fmt::format("{}: earlier {}, now unset", key, value.dump()));
    }
  }
  const nlohmann::json& old_sessions = stored.at("sessions");
  const nlohmann::json& new_sessions = wanted.at("sessions");
  for (std::size_t k = 0; k < static_cast<std::size_t>(n_completed); ++k) {
    if (k >= new_sessions.size()) break;  // a shorter run: the completed sessions stay
    if (k >= old_sessions.size() || old_sessions[k] != new_sessions[k]) {
      add(fmt::format("session {}: earlier {}, now {}", k,
                      k < old_sessions.size() ? old_sessions[k].dump() : "none",
                      new_sessions[k].dump()));
    }
  }
  return differences;
}

nlohmann::json baseline_settings(const RunOptions& options, const scene::Dataset& dataset) {
  nlohmann::json doc{{"threshold", options.rule.threshold},
                     {"n_lookahead", scene::kMaxLookahead},
                     {"n_nodes", dataset.vocabulary.size()},
                     {"vocabulary", vocabulary_fingerprint(dataset.vocabulary)}};
  add_rule_settings(options, doc);
  return doc;
}

}  // namespace streak::experiment
