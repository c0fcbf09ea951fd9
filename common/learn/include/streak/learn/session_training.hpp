// SPDX-License-Identifier: Apache-2.0
// One learning session's training loop (algorithm.md sections 3-4): epochs over a TrainingOrder,
// batch size 1, one Adam step per sample on its weight (SessionSample::weight) times L_model plus,
// when given, the consolidation penalty's gradient. This is the function both the experiment runner
// and the DDS trainer service call, so equal inputs give bitwise equal weights.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "streak/learn/consolidation.hpp"
#include "streak/learn/training_order.hpp"
#include "streak/model/trainer.hpp"

namespace streak::learn {

struct EpochProgress {
  std::int32_t epoch = 0;  // 0-based, just finished
  std::int32_t n_epochs = 0;
  std::int64_t n_samples = 0;  // per epoch
  double mean_loss = 0.0;      // mean L_model over the epoch (before each step's update)
  double penalty = 0.0;        // consolidation penalty at the end of the epoch (0 if none)
  // Over the epoch's steps (each before its update): evaluated nodes whose argmax parent differs
  // from their input parent, and those whose target parent does. Their ratio says whether the
  // model predicts as many moves as happen (STREAK too conservative: far below 1).
  std::int64_t n_predicted_moves = 0;
  std::int64_t n_true_moves = 0;
  double elapsed_s = 0.0;      // since the session started
  double eta_s = 0.0;          // remaining epochs at the mean epoch time so far
  double samples_per_s = 0.0;  // over the session so far
};

using ProgressFn = std::function<void(const EpochProgress&)>;

struct SessionTrainingResult {
  std::vector<double> epoch_loss;        // n_epochs, mean L_model per epoch
  std::vector<double> epoch_penalty;     // n_epochs, the penalty at the end of each (0 if none)
  std::vector<double> epoch_move_ratio;  // n_epochs, n_predicted_moves / n_true_moves
  double final_penalty = 0.0;
  std::int64_t n_steps = 0;  // Adam steps taken
  double seconds = 0.0;      // wall time of the loop
};

// Distillation on replay steps (replay.hpp): items of a session before `session` are replay;
// their soft target is the teacher's output on the same input.
struct ReplayDistillation {
  model::Gtm<float>* teacher = nullptr;  // theta^{k-1}, not trained
  float weight = 0.0f;                   // alpha
  std::int32_t session = 0;              // k
};

// Trains trainer.model() for n_epochs (>= 1) over order (not empty): for each epoch, for each
// sample of order.epoch(e), trainer.train_step(sample, penalty gradient if consolidation is
// given and active, weight item.weight, the teacher's soft target on replay steps if distill is
// given). progress (optional) is called after every epoch.
SessionTrainingResult train_session(model::GtmTrainer& trainer, TrainingOrder& order,
                                    const Consolidation* consolidation, std::int32_t n_epochs,
                                    const ProgressFn& progress = {},
                                    const ReplayDistillation* distill = nullptr);

}  // namespace streak::learn
