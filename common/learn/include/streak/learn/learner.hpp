// SPDX-License-Identifier: Apache-2.0
// The training half of a continual-learning strategy (algorithm.md section 4): a Learner owns the
// model, its trainer (Adam state) and the consolidation state, and trains learning sessions
// LS_0, LS_1, ... in order on training sets it is given (training_set.hpp). It knows nothing of
// the memory buffer: the offline StrategyRunner adds the memory and its curation around it, and
// the DDS trainer gets the memory's samples in the buffer service's training set.
//
//   finetuned: start from theta^{k-1} (LS_0: the seeded initialisation), train on D_k.
//   joint:     re-initialise the model (same seed) and Adam, train on D_0..D_k shuffled.
//   streak:    start from theta^{k-1}, train on D_k + M_{k-1} (placed and weighted by
//              ReplayConfig) with the penalty (from LS_1 on); then F at theta^k over the
//              session's training set or D_k (FisherData), folded in by the FisherMode, and
//              the anchor theta^k.
//
// Adam's moments and step count carry over from session to session for finetuned and streak
// (one online learner that never restarts) unless reset_adam: then every session starts a fresh
// Adam, as the reference GTM code builds a new optimiser per session. joint always restarts it.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>

#include "streak/core/result.hpp"
#include "streak/learn/consolidation.hpp"
#include "streak/learn/curation.hpp"
#include "streak/learn/replay.hpp"
#include "streak/learn/seed.hpp"
#include "streak/learn/session_sample.hpp"
#include "streak/learn/session_training.hpp"
#include "streak/learn/strategy_checkpoint.hpp"
#include "streak/learn/training_order.hpp"
#include "streak/model/adam.hpp"
#include "streak/model/dynamic_mask.hpp"
#include "streak/model/gtm.hpp"
#include "streak/model/trainer.hpp"

namespace streak::learn {

// What training a session takes: the trainer service's whole learning configuration.
inline constexpr std::int32_t kDefaultEpochs = 50;  // per session (paper)

struct TrainingConfig {
  Strategy strategy = Strategy::kStreak;
  std::int32_t n_epochs = kDefaultEpochs;
  std::uint64_t seed = kDefaultSeed;                      // model initialisation, joint shuffle
  model::AdamConfig adam;                                 // lr 1e-3
  bool reset_adam = false;                                // finetuned, streak
  ConsolidationConfig consolidation;                      // streak only
  ReplayConfig replay;                                    // streak only
  JointShuffle joint_shuffle = JointShuffle::kEachEpoch;  // joint only
};

// kConfig for n_epochs < 1, a non-positive learning rate or an invalid sub-config.
Status validate_training_config(const TrainingConfig& config);

struct SessionOutcome {
  std::int32_t session = 0;
  std::int64_t n_new_samples = 0;     // |D_k|
  std::int64_t n_replay_samples = 0;  // streak: |M_{k-1}|; joint: |D_0..D_{k-1}|
  std::int64_t n_train_samples = 0;   // per epoch
  SessionTrainingResult training;
  double fisher_seconds = 0.0;             // streak
  std::optional<CurationReport> curation;  // streak, offline: the rebuild to M_k
};

class Learner {
 public:
  // config must be valid.
  Learner(model::DynamicMask mask, TrainingConfig config);

  const TrainingConfig& config() const { return config_; }
  std::int32_t n_completed_sessions() const { return n_completed_; }
  model::Gtm<float>& model() { return *model_; }
  const model::Gtm<float>& model() const { return *model_; }
  const model::GtmTrainer& trainer() const { return *trainer_; }
  const Consolidation& consolidation() const { return consolidation_; }

  // Trains LS_k, k = n_completed_sessions(), on a TrainingSet's D_k (stream order) and others
  // (key order; finetuned: unused) and, for streak, sets the Fisher and anchor. The samples must
  // stay alive during the call.
  SessionOutcome train(std::span<const SessionSample> fresh, std::span<const SessionSample> others,
                       const ProgressFn& progress = {});

  // Joint only: counts LS_k as done without training it. Joint trains every session from a fresh
  // model and Adam on D_0..D_k with the same seed, so no later session depends on LS_k.
  void skip_session();

  // The model state after the last completed session, without memory (kState if none completed).
  Result<StrategyCheckpoint> checkpoint() const;
  // Continues after checkpoint's model state: parameters, Adam state, Fisher and anchor.
  // kValidation for another strategy, a layout mismatch or no completed session.
  Status restore(const StrategyCheckpoint& checkpoint);

 private:
  void reset_model();

  model::DynamicMask mask_;
  TrainingConfig config_;
  std::unique_ptr<model::Gtm<float>> model_;
  std::unique_ptr<model::GtmTrainer> trainer_;
  Consolidation consolidation_;
  std::int32_t n_completed_ = 0;
};

}  // namespace streak::learn
