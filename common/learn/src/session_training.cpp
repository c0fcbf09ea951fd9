// SPDX-License-Identifier: Apache-2.0
// The epoch loop of one learning session (see session_training.hpp).
#include "streak/learn/session_training.hpp"

#include <chrono>

#include "streak/core/check.hpp"
#include "streak/model/edges.hpp"

namespace streak::learn {
namespace {

// Predicted and true moves of evaluated nodes over an epoch's steps.
struct MoveCounts {
  std::int64_t predicted = 0;
  std::int64_t truth = 0;

  // After a step on sample: the model's last forward pass is the step's (before its update).
  void add(const model::Gtm<float>& model, const scene::Sample& sample) {
    const auto probabilities = model.output().probabilities;
    const model::DynamicMask& mask = model.mask();
    for (const std::int32_t i : mask.evaluated_rows()) {
      const auto row = static_cast<std::size_t>(i);
      Eigen::Index argmax = 0;
      probabilities.row(i).maxCoeff(&argmax);
      predicted += static_cast<scene::NodeIndex>(argmax) != sample.before[row] ? 1 : 0;
      truth += sample.after[row] != sample.before[row] ? 1 : 0;
    }
  }
  double ratio() const {
    return truth > 0 ? static_cast<double>(predicted) / static_cast<double>(truth) : 0.0;
  }
};

}  // namespace

SessionTrainingResult train_session(model::GtmTrainer& trainer, TrainingOrder& order,
                                    const Consolidation* consolidation, std::int32_t n_epochs,
                                    const ProgressFn& progress, const ReplayDistillation* distill) {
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

  Eigen::MatrixXf teacher_edges;
  SessionTrainingResult result;
  result.epoch_loss.reserve(static_cast<std::size_t>(n_epochs));
  for (std::int32_t epoch = 0; epoch < n_epochs; ++epoch) {
    double loss_sum = 0.0;
    MoveCounts moves;
    const std::vector<SessionSample>& samples = order.epoch(epoch);
    for (const SessionSample& item : samples) {
      const model::GtmTrainer::SoftTarget* soft = nullptr;
      model::GtmTrainer::SoftTarget teacher_output;
      if (distill != nullptr && item.key.session < distill->session) {
        // The teacher's view stays valid: the student's passes use the student's workspace.
        model::one_hot_edges(item.sample->before, teacher_edges);
        teacher_output.probabilities =
            distill->teacher->forward(teacher_edges, item.sample->time_min).probabilities.data();
        teacher_output.weight = distill->weight;
        soft = &teacher_output;
      }
      loss_sum += static_cast<double>(
          trainer.train_step(*item.sample, penalty_gradient, item.weight, soft));
      moves.add(trainer.model(), *item.sample);  // the step's forward pass, before its update
    }
    result.n_steps += static_cast<std::int64_t>(samples.size());
    result.epoch_loss.push_back(loss_sum / static_cast<double>(samples.size()));
    const double penalty =
        consolidation != nullptr ? consolidation->penalty(trainer.model().params()) : 0.0;
    result.epoch_penalty.push_back(penalty);
    result.epoch_move_ratio.push_back(moves.ratio());
    if (progress) {
      const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
      EpochProgress p;
      p.epoch = epoch;
      p.n_epochs = n_epochs;
      p.n_samples = static_cast<std::int64_t>(samples.size());
      p.mean_loss = result.epoch_loss.back();
      p.penalty = penalty;
      p.n_predicted_moves = moves.predicted;
      p.n_true_moves = moves.truth;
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
