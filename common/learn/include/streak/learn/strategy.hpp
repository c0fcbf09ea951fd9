// SPDX-License-Identifier: Apache-2.0
// The three continual-learning strategies (algorithm.md section 4) as one small driver over
// training_order, session_training, consolidation and curation. A StrategyRunner owns the model,
// its trainer (Adam state) and the consolidation state, uses a MemoryStore for the buffer, and
// runs learning sessions LS_0, LS_1, ... in order:
//
//   finetuned: start from theta^{k-1} (LS_0: the seeded initialisation), train on D_k.
//   joint:     re-initialise the model (same seed) and Adam, train on D_0..D_k shuffled.
//   streak:    start from theta^{k-1}, train on D_k + M_{k-1} (placed and weighted by
//              ReplayConfig) with the penalty (from LS_1 on); then F at theta^k over the
//              session's training set or D_k (FisherData), folded in by the FisherMode, anchor
//              theta^k, and the buffer rebuilt to M_k with theta^k (BufferConfig's selection).
//
// Adam's moments and step count carry over from session to session for finetuned and streak
// (one online learner that never restarts) unless reset_adam: then every session starts a fresh
// Adam, as the reference GTM code builds a new optimiser per session. joint always restarts it.
//
// Named presets (strategy_preset): "finetuned", "joint", "streak" (the default STREAK, chosen on
// validation days: stratified selection, beta 5, lambda 0) and "streak-paper"
// (the paper's recipe as algorithm.md reads it: mean-feature selection, lambda 200, Adam kept).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "streak/core/result.hpp"
#include "streak/learn/buffer_quota.hpp"
#include "streak/learn/consolidation.hpp"
#include "streak/learn/curation.hpp"
#include "streak/learn/memory_store.hpp"
#include "streak/learn/replay.hpp"
#include "streak/learn/session_training.hpp"
#include "streak/learn/strategy_checkpoint.hpp"
#include "streak/learn/training_order.hpp"
#include "streak/learn/training_set.hpp"
#include "streak/model/adam.hpp"
#include "streak/model/dynamic_mask.hpp"
#include "streak/model/gtm.hpp"
#include "streak/model/trainer.hpp"

namespace streak::learn {

struct StrategyConfig {
  Strategy strategy = Strategy::kStreak;
  std::int32_t n_epochs = 50;                             // per session (paper)
  std::uint64_t seed = 1;                                 // model initialisation, joint shuffle
  model::AdamConfig adam;                                 // lr 1e-3
  bool reset_adam = false;                                // finetuned, streak
  ConsolidationConfig consolidation;                      // streak only
  BufferConfig buffer;                                    // streak only
  ReplayConfig replay;                                    // streak only
  JointShuffle joint_shuffle = JointShuffle::kEachEpoch;  // joint only
};

// kConfig for n_epochs < 1, a non-positive learning rate or an invalid sub-config.
Status validate_strategy_config(const StrategyConfig& config);

// A named strategy: "finetuned", "joint" (or "complete"), "streak", "streak-paper". kConfig for
// another name.
Result<StrategyConfig> strategy_preset(std::string_view name);
// The preset names, in report order.
std::vector<std::string> strategy_preset_names();

struct SessionOutcome {
  std::int32_t session = 0;
  std::int64_t n_new_samples = 0;     // |D_k|
  std::int64_t n_replay_samples = 0;  // streak: |M_{k-1}|; joint: |D_0..D_{k-1}|
  std::int64_t n_train_samples = 0;   // per epoch
  SessionTrainingResult training;
  double fisher_seconds = 0.0;             // streak
  std::optional<CurationReport> curation;  // streak: the rebuild to M_k
};

// Looks a sample up by key (checkpoint restore rebuilds the memory from the dataset).
using SampleLookup = std::function<const scene::Sample*(const SampleKey&)>;

class StrategyRunner {
 public:
  // store must outlive the runner; the runner clears it. config must be valid.
  StrategyRunner(model::DynamicMask mask, StrategyConfig config, MemoryStore& store);

  const StrategyConfig& config() const { return config_; }
  std::int32_t n_completed_sessions() const { return n_completed_; }
  model::Gtm<float>& model() { return *model_; }
  const model::Gtm<float>& model() const { return *model_; }
  const model::GtmTrainer& trainer() const { return *trainer_; }
  const Consolidation& consolidation() const { return consolidation_; }

  // Runs LS_k, k = n_completed_sessions(): sessions[j] = D_j (session_samples(.., j)) for
  // j = 0..k at least (joint reads them all, the others only sessions[k]). The samples must stay
  // alive during the call. Errors: the store's.
  Result<SessionOutcome> run_session(std::span<const std::vector<SessionSample>> sessions,
                                     const ProgressFn& progress = {});
  // The training half of run_session for a training set that comes from elsewhere (the DDS
  // trainer gets it from the buffer service): a TrainingSet's D_k in stream order and `others`
  // in key order (finetuned: unused). Trains LS_k and, for
  // streak, sets the Fisher and anchor; the memory store is not touched (no curation).
  Result<SessionOutcome> train_given(std::span<const SessionSample> fresh,
                                     std::span<const SessionSample> others,
                                     const ProgressFn& progress = {});

  // The state after the last completed session (kState if none completed).
  Result<StrategyCheckpoint> checkpoint() const;
  // Continues after checkpoint: parameters, Adam state, Fisher and anchor, memory (samples
  // looked up by key). kValidation for another strategy, a layout mismatch or a key the lookup
  // does not know.
  Status restore(const StrategyCheckpoint& checkpoint, const SampleLookup& lookup);

 private:
  void reset_model();

  model::DynamicMask mask_;
  StrategyConfig config_;
  MemoryStore& store_;
  std::unique_ptr<model::Gtm<float>> model_;
  std::unique_ptr<model::GtmTrainer> trainer_;
  Consolidation consolidation_;
  std::int32_t n_completed_ = 0;
};

}  // namespace streak::learn
