// SPDX-License-Identifier: Apache-2.0
// The training half of a strategy: one learning session of finetuned, joint or STREAK (see
// learner.hpp).
#include "streak/learn/learner.hpp"

#include <chrono>
#include <cmath>
#include <optional>
#include <utility>

#include "streak/core/check.hpp"

namespace streak::learn {

Status validate_training_config(const TrainingConfig& config) {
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
  return ok_status();
}

Learner::Learner(model::DynamicMask mask, TrainingConfig config)
    : mask_(std::move(mask)),
      config_(config),
      model_(std::make_unique<model::Gtm<float>>(mask_, config_.seed)),
      trainer_(std::make_unique<model::GtmTrainer>(*model_, model::AdamRule(config_.adam))),
      consolidation_(config_.consolidation) {
  STREAK_CHECK(validate_training_config(config_).ok(), "Learner: invalid config");
}

void Learner::reset_model() {
  const model::Gtm<float> fresh(mask_, config_.seed);
  model_->params() = fresh.params();
  trainer_->set_adam_state(model::AdamState<float>::zeros(model_->n_params()));
}

void Learner::skip_session() {
  STREAK_CHECK(config_.strategy == Strategy::kJoint, "only joint sessions can be skipped");
  ++n_completed_;
}

SessionOutcome Learner::train(std::span<const SessionSample> fresh,
                              std::span<const SessionSample> others, const ProgressFn& progress) {
  const std::int32_t k = n_completed_;
  STREAK_CHECK(!fresh.empty(), "Learner::train: D_k has no samples");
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

  // F at theta^k over this session's training set (or D_k), anchor theta^k. With lambda = 0
  // the penalty and its gradient are zero whatever F is: no Fisher pass.
  if (streak && config_.consolidation.lambda > 0.0) {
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

Result<StrategyCheckpoint> Learner::checkpoint() const {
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
  return out;
}

Status Learner::restore(const StrategyCheckpoint& checkpoint) {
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
  n_completed_ = checkpoint.session + 1;
  return ok_status();
}

}  // namespace streak::learn
