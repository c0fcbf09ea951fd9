// SPDX-License-Identifier: Apache-2.0
// The strategy driver: one learning session of finetuned, joint or STREAK (see strategy.hpp).
#include "streak/learn/strategy.hpp"

#include <chrono>
#include <cmath>
#include <optional>
#include <utility>

#include "streak/core/check.hpp"

namespace streak::learn {

Status validate_strategy_config(const StrategyConfig& config) {
  if (config.n_epochs < 1) {
    return make_error(ErrorCode::kConfig, "epochs must be >= 1, got {}", config.n_epochs);
  }
  if (!(config.adam.learning_rate > 0.0) || !std::isfinite(config.adam.learning_rate)) {
    return make_error(ErrorCode::kConfig, "the learning rate must be positive, got {}",
                      config.adam.learning_rate);
  }
  if (Status status = validate_consolidation_config(config.consolidation); !status) return status;
  if (!(config.replay.distill >= 0.0) || !std::isfinite(config.replay.distill)) {
    return make_error(ErrorCode::kConfig, "the distillation weight must be finite and >= 0, got {}",
                      config.replay.distill);
  }
  return validate_buffer_config(config.buffer);
}

Result<StrategyConfig> strategy_preset(std::string_view name) {
  StrategyConfig config;
  if (name == "streak-paper") {
    config.strategy = Strategy::kStreak;
    return config;  // every default is the paper's reading
  }
  if (name == "streak") {
    // Chosen on validation days (docs/results.md, sweep stages proxy and proxy-replay: households
    // 0-2, 20 epochs, seed 1): replay that covers the day, twice the paper's memory (beta 5, the
    // smallest of the paper's 5, 10, 15), no penalty. Provisional until the 3-seed and 50-epoch
    // stages confirm it.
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

std::vector<std::string> strategy_preset_names() {
  return {"finetuned", "joint", "streak", "streak-paper"};
}

StrategyRunner::StrategyRunner(model::DynamicMask mask, StrategyConfig config, MemoryStore& store)
    : mask_(std::move(mask)),
      config_(config),
      store_(store),
      model_(std::make_unique<model::Gtm<float>>(mask_, config_.seed)),
      trainer_(std::make_unique<model::GtmTrainer>(*model_, model::AdamRule(config_.adam))),
      consolidation_(config_.consolidation) {
  STREAK_CHECK(validate_strategy_config(config_).ok(), "StrategyRunner: invalid config");
  STREAK_CHECK(store_.clear().ok(), "StrategyRunner: cannot clear the memory store");
}

void StrategyRunner::reset_model() {
  const model::Gtm<float> fresh(mask_, config_.seed);
  model_->params() = fresh.params();
  trainer_->set_adam_state(model::AdamState<float>::zeros(model_->n_params()));
}

Result<SessionOutcome> StrategyRunner::run_session(
    std::span<const std::vector<SessionSample>> sessions, const ProgressFn& progress) {
  const std::int32_t k = n_completed_;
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
  auto outcome = train_given(set.fresh, set.others, progress);
  if (!outcome || config_.strategy != Strategy::kStreak) return outcome;
  // M_k under theta^k.
  BufferCurator curator(store_, config_.buffer, config_.seed);
  auto report = curator.rebuild(*model_, k, fresh);
  if (!report) return report.error();
  outcome->curation = std::move(*report);
  return outcome;
}

Result<SessionOutcome> StrategyRunner::train_given(std::span<const SessionSample> fresh,
                                                   std::span<const SessionSample> others,
                                                   const ProgressFn& progress) {
  const std::int32_t k = n_completed_;
  STREAK_CHECK(!fresh.empty(), "train_given: D_k has no samples");
  SessionOutcome outcome;
  outcome.session = k;
  outcome.n_new_samples = static_cast<std::int64_t>(fresh.size());

  TrainingOrderInput input;
  input.strategy = config_.strategy;
  input.new_samples = fresh;
  input.seed = config_.seed;
  input.joint_shuffle = config_.joint_shuffle;
  input.replay_config = config_.replay;
  switch (config_.strategy) {
    case Strategy::kFinetuned: break;
    case Strategy::kJoint:
      input.history = others;
      reset_model();  // from scratch every session
      break;
    case Strategy::kStreak: input.replay = others; break;
  }
  if (config_.reset_adam && config_.strategy != Strategy::kJoint) {
    trainer_->set_adam_state(model::AdamState<float>::zeros(model_->n_params()));
  }
  outcome.n_replay_samples =
      config_.strategy == Strategy::kFinetuned ? 0 : static_cast<std::int64_t>(others.size());
  TrainingOrder order = build_training_order(input);
  outcome.n_train_samples = static_cast<std::int64_t>(order.size());

  const bool streak = config_.strategy == Strategy::kStreak;
  // Distillation toward theta^{k-1}, frozen here before the session trains.
  std::optional<model::Gtm<float>> teacher;
  ReplayDistillation distill;
  if (streak && config_.replay.distill > 0.0 && !others.empty()) {
    teacher.emplace(mask_, model_->params());
    distill = {&*teacher, static_cast<float>(config_.replay.distill), k};
  }
  outcome.training = train_session(*trainer_, order, streak ? &consolidation_ : nullptr,
                                   config_.n_epochs, progress, teacher ? &distill : nullptr);

  if (streak) {
    // F at theta^k over this session's training set (or D_k), anchor theta^k.
    const auto start = std::chrono::steady_clock::now();
    const bool new_only = config_.consolidation.fisher_data == FisherData::kNewSamples;
    consolidation_.consolidate(compute_fisher(*model_, new_only ? fresh : order.samples()),
                               model_->params());
    outcome.fisher_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  ++n_completed_;
  return outcome;
}

Result<StrategyCheckpoint> StrategyRunner::checkpoint() const {
  if (n_completed_ == 0) {
    return make_error(ErrorCode::kState, "no completed session to checkpoint");
  }
  StrategyCheckpoint out;
  out.strategy = strategy_name(config_.strategy);
  out.session = n_completed_ - 1;
  out.model.n_nodes = model_->n_nodes();
  out.model.params = model_->params();
  out.model.adam = trainer_->adam_state();
  if (consolidation_.active()) {
    out.model.fisher = consolidation_.fisher();
    out.model.anchor = consolidation_.anchor();
  }
  auto sessions = store_.list_sessions();
  if (!sessions) return sessions.error();
  out.memory_sessions = *sessions;
  auto samples = load_all(store_);
  if (!samples) return samples.error();
  for (const MemorySample& m : *samples)
    out.memory.push_back(MemoryRecord{m.key, m.weight, m.rank});
  return out;
}

Status StrategyRunner::restore(const StrategyCheckpoint& checkpoint, const SampleLookup& lookup) {
  if (checkpoint.strategy != strategy_name(config_.strategy)) {
    return make_error(ErrorCode::kValidation, "checkpoint of strategy '{}' offered to '{}'",
                      checkpoint.strategy, strategy_name(config_.strategy));
  }
  if (Status status = model::check_checkpoint_layout(checkpoint.model, model_->layout()); !status) {
    return status;
  }
  if (checkpoint.session < 0) {
    return make_error(ErrorCode::kValidation, "checkpoint without a completed session");
  }
  model_->params() = checkpoint.model.params;
  trainer_->set_adam_state(checkpoint.model.adam
                               ? *checkpoint.model.adam
                               : model::AdamState<float>::zeros(model_->n_params()));
  consolidation_ = Consolidation(config_.consolidation);
  if (checkpoint.model.fisher && checkpoint.model.anchor) {
    consolidation_.restore(*checkpoint.model.fisher, *checkpoint.model.anchor);
  }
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
  n_completed_ = checkpoint.session + 1;
  return ok_status();
}

}  // namespace streak::learn
