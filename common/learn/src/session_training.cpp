// SPDX-License-Identifier: Apache-2.0
// The epoch loop of one learning session (see session_training.hpp).
#include "streak/learn/session_training.hpp"

#include <chrono>

#include "streak/core/check.hpp"

namespace streak::learn {

SessionTrainingResult train_session(model::GtmTrainer& trainer, TrainingOrder& order,
                                    const Consolidation* consolidation, std::int32_t n_epochs,
                                    const ProgressFn& progress) {
  STREAK_CHECK(n_epochs >= 1, "train_session: n_epochs must be >= 1");
  STREAK_CHECK(order.size() > 0, "train_session: empty training order");
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();

  model::GtmTrainer::ExtraGradient penalty_gradient;
  if (consolidation != nullptr && consolidation->active()) {
    penalty_gradient = [consolidation](const Eigen::VectorXf& params, Eigen::VectorXf& grad) {
      consolidation->add_gradient(params, grad);
    };
  }

  SessionTrainingResult result;
  result.epoch_loss.reserve(static_cast<std::size_t>(n_epochs));
  for (std::int32_t epoch = 0; epoch < n_epochs; ++epoch) {
    double loss_sum = 0.0;
    const std::vector<SessionSample>& samples = order.epoch(epoch);
    for (const SessionSample& item : samples) {
      loss_sum += static_cast<double>(trainer.train_step(*item.sample, penalty_gradient));
    }
    result.n_steps += static_cast<std::int64_t>(samples.size());
    result.epoch_loss.push_back(loss_sum / static_cast<double>(samples.size()));
    if (progress) {
      const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
      EpochProgress p;
      p.epoch = epoch;
      p.n_epochs = n_epochs;
      p.n_samples = static_cast<std::int64_t>(samples.size());
      p.mean_loss = result.epoch_loss.back();
      p.penalty = consolidation != nullptr ? consolidation->penalty(trainer.model().params()) : 0.0;
      p.elapsed_s = elapsed;
      p.eta_s = elapsed / (epoch + 1) * (n_epochs - epoch - 1);
      p.samples_per_s = elapsed > 0.0 ? static_cast<double>(result.n_steps) / elapsed : 0.0;
      progress(p);
    }
  }
  result.final_penalty =
      consolidation != nullptr ? consolidation->penalty(trainer.model().params()) : 0.0;
  result.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return result;
}

}  // namespace streak::learn
