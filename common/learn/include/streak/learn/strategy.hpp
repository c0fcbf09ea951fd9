// SPDX-License-Identifier: Apache-2.0
// The three continual-learning strategies (algorithm.md section 4) as run offline: a
// StrategyRunner is a Learner (learner.hpp: the model, Adam, the consolidation, the training of
// a session) plus the memory buffer, held in a MemoryStore and rebuilt after every STREAK session
// to M_k with theta^k (BufferConfig's selection, curation.hpp). It runs learning sessions LS_0,
// LS_1, ... in order, each on the TrainingSet of its strategy (training_set.hpp).
//
// Named presets (strategy_preset): "finetuned", "joint", "streak" (the default STREAK, chosen on
// validation days: stratified selection, beta 5, lambda 0) and "streak-paper"
// (the paper's recipe as algorithm.md reads it: mean-feature selection, lambda 200, Adam kept).
#pragma once

#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "streak/core/result.hpp"
#include "streak/learn/buffer_quota.hpp"
#include "streak/learn/learner.hpp"
#include "streak/learn/memory_store.hpp"
#include "streak/learn/session_sample.hpp"
#include "streak/learn/strategy_checkpoint.hpp"
#include "streak/model/dynamic_mask.hpp"
#include "streak/model/gtm.hpp"

namespace streak::learn {

// A whole strategy's settings: the Learner's, and for STREAK the memory buffer's.
struct StrategyConfig : TrainingConfig {
  BufferConfig buffer;  // streak only
};

// kConfig for an invalid training or buffer config.
Status validate_strategy_config(const StrategyConfig& config);

// A named strategy: "finetuned", "joint" (or "complete"), "streak", "streak-paper". kConfig for
// another name.
Result<StrategyConfig> strategy_preset(std::string_view name);
// The preset names, in report order.
std::vector<std::string> strategy_preset_names();
// The presets for a --help: "finetuned (...), joint (...), ...".
std::string strategy_presets_help();

// Looks a sample up by key (checkpoint restore rebuilds the memory from the dataset).
using SampleLookup = std::function<const scene::Sample*(const SampleKey&)>;

class StrategyRunner {
 public:
  // store must outlive the runner; the runner clears it. config must be valid.
  StrategyRunner(model::DynamicMask mask, StrategyConfig config, MemoryStore& store);

  const StrategyConfig& config() const { return config_; }
  std::int32_t n_completed_sessions() const { return learner_.n_completed_sessions(); }
  model::Gtm<float>& model() { return learner_.model(); }
  const model::Gtm<float>& model() const { return learner_.model(); }
  const model::GtmTrainer& trainer() const { return learner_.trainer(); }
  const Consolidation& consolidation() const { return learner_.consolidation(); }

  // Runs LS_k, k = n_completed_sessions(): sessions[j] = D_j (session_samples(.., j)) for
  // j = 0..k at least (joint reads them all, the others only sessions[k]). The samples must stay
  // alive during the call. Errors: the store's.
  Result<SessionOutcome> run_session(std::span<const std::vector<SessionSample>> sessions,
                                     const ProgressFn& progress = {});
  // Joint only: LS_k counts as done untrained (Learner::skip_session).
  void skip_session() { learner_.skip_session(); }

  // The state after the last completed session (kState if none completed).
  Result<StrategyCheckpoint> checkpoint() const;
  // Continues after checkpoint: parameters, Adam state, Fisher and anchor, memory (samples
  // looked up by key). kValidation for another strategy, a layout mismatch or a key the lookup
  // does not know.
  Status restore(const StrategyCheckpoint& checkpoint, const SampleLookup& lookup);

 private:
  StrategyConfig config_;
  Learner learner_;
  MemoryStore& store_;
};

}  // namespace streak::learn
