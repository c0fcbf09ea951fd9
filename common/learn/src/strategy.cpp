// SPDX-License-Identifier: Apache-2.0
// The offline strategy driver: a Learner plus the memory buffer (see strategy.hpp).
#include "streak/learn/strategy.hpp"

#include <array>
#include <utility>

#include <fmt/format.h>

#include "streak/core/check.hpp"
#include "streak/learn/curation.hpp"
#include "streak/learn/training_set.hpp"

namespace streak::learn {

Status validate_strategy_config(const StrategyConfig& config) {
  if (Status status = validate_training_config(config); !status) return status;
  return validate_buffer_config(config.buffer);
}

Result<StrategyConfig> strategy_preset(std::string_view name) {
  StrategyConfig config;
  if (name == "streak-paper") {
    config.strategy = Strategy::kStreak;
    return config;  // every default is the paper's reading
  }
  if (name == "streak") {
    // Chosen on validation days (docs/results.md: proxy stages on households 0-2, then all five
    // households at 50 epochs and 3 seeds, 28.05 +- 1.60 Moved Correct after LS4): replay that
    // covers the day, twice the paper's memory (beta 5, the smallest of the paper's 5, 10, 15),
    // no penalty.
    config.strategy = Strategy::kStreak;
    config.buffer.selection = SelectionRule::kStratified;
    config.buffer.beta = 5.0;
    config.consolidation.lambda = 0.0;
    return config;
  }
  auto strategy = parse_strategy(name);
  if (!strategy) {
    return make_error(ErrorCode::kConfig,
                      "unknown strategy '{}' (finetuned, joint (or complete), streak, "
                      "streak-paper)",
                      name);
  }
  config.strategy = *strategy;
  return config;
}

namespace {

struct Preset {
  const char* name;
  const char* summary;
};
constexpr std::array kPresets{
    Preset{"finetuned", "the lower bound: D_k alone"},
    Preset{"joint", "or complete, the upper bound: D_0..D_k from scratch"},
    Preset{"streak", "the default STREAK"},
    Preset{"streak-paper", "the paper's recipe"},
};

}  // namespace

std::vector<std::string> strategy_preset_names() {
  std::vector<std::string> names;
  for (const Preset& preset : kPresets) names.emplace_back(preset.name);
  return names;
}

std::string strategy_presets_help() {
  std::string help;
  for (const Preset& preset : kPresets) {
    help += fmt::format("{}{} ({})", help.empty() ? "" : ", ", preset.name, preset.summary);
  }
  return help;
}

StrategyRunner::StrategyRunner(model::DynamicMask mask, StrategyConfig config, MemoryStore& store)
    : config_(config), learner_(std::move(mask), config_), store_(store) {
  STREAK_CHECK(validate_strategy_config(config_).ok(), "StrategyRunner: invalid config");
  STREAK_CHECK(store_.clear().ok(), "StrategyRunner: cannot clear the memory store");
}

Result<SessionOutcome> StrategyRunner::run_session(
    std::span<const std::vector<SessionSample>> sessions, const ProgressFn& progress) {
  const std::int32_t k = learner_.n_completed_sessions();
  STREAK_CHECK(static_cast<std::int32_t>(sessions.size()) > k, "run_session: D_k is missing");
  const std::vector<SessionSample>& fresh = sessions[static_cast<std::size_t>(k)];

  std::vector<MemorySample> memory;  // M_{k-1}: owned here while training
  if (TrainingSet::draws_on_memory(config_.strategy)) {
    auto loaded = load_all(store_);
    if (!loaded) return loaded.error();
    memory = std::move(*loaded);
  }
  const TrainingSet set = TrainingSet::compose(config_.strategy, fresh,
                                               sessions.first(static_cast<std::size_t>(k)), memory);
  SessionOutcome outcome = learner_.train(set.fresh, set.others, progress);
  if (config_.strategy != Strategy::kStreak) return outcome;
  // M_k under theta^k.
  BufferCurator curator(store_, config_.buffer, config_.seed);
  auto report = curator.rebuild(learner_.model(), k, fresh);
  if (!report) return report.error();
  outcome.curation = std::move(*report);
  return outcome;
}

Result<StrategyCheckpoint> StrategyRunner::checkpoint() const {
  auto out = learner_.checkpoint();
  if (!out) return out;
  auto sessions = store_.list_sessions();
  if (!sessions) return sessions.error();
  out->memory_sessions = *sessions;
  auto samples = load_all(store_);
  if (!samples) return samples.error();
  for (const MemorySample& m : *samples)
    out->memory.push_back(MemoryRecord{m.key, m.weight, m.rank});
  return out;
}

Status StrategyRunner::restore(const StrategyCheckpoint& checkpoint, const SampleLookup& lookup) {
  if (Status status = learner_.restore(checkpoint); !status) return status;
  if (Status status = store_.clear(); !status) return status;
  for (const MemorySession& info : checkpoint.memory_sessions) {
    std::vector<MemorySample> samples;
    for (const MemoryRecord& record : checkpoint.memory) {
      if (record.key.session != info.session) continue;
      const scene::Sample* sample = lookup(record.key);
      if (sample == nullptr) {
        return make_error(ErrorCode::kValidation,
                          "checkpoint memory names sample (session {}, day {}, index {}) that the "
                          "dataset does not have",
                          record.key.session, record.key.day, record.key.index);
      }
      samples.push_back(MemorySample{record.key, record.weight, record.rank, *sample});
    }
    if (Status status = store_.replace_session(info, std::move(samples)); !status) return status;
  }
  return ok_status();
}

}  // namespace streak::learn
