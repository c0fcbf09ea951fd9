// SPDX-License-Identifier: Apache-2.0
// The launcher's DDS view of the pipeline (see watcher.hpp).
#include "watcher.hpp"

#include <cmath>

#include <spdlog/spdlog.h>

namespace streak::launch {
namespace {

// "07:30" for minutes since midnight (times past midnight wrap).
std::string clock_time(double time_min) {
  const int minutes = static_cast<int>(std::floor(time_min)) % 1440;
  return fmt::format("{:02d}:{:02d}", minutes / 60, minutes % 60);
}

}  // namespace

Status Watcher::open(dds::ServiceContext& ctx) {
  auto events = dds::Reader<msg::SessionEventPubSubType>::create(
      ctx, dds::topics::kSampleEvents, [this](msg::SessionEvent&& e) { on_sample_event(e); });
  if (!events) return events.error();
  events_ = std::move(*events);
  auto progress = dds::Reader<msg::TrainingProgressPubSubType>::create(
      ctx, dds::topics::kTrainingProgress, [this](msg::TrainingProgress&& p) { on_progress(p); });
  if (!progress) return progress.error();
  progress_ = std::move(*progress);
  auto snapshots = dds::Reader<msg::ModelSnapshotPubSubType>::create(
      ctx, dds::topics::kModelSnapshots, [this](msg::ModelSnapshot&& s) { on_snapshot(s); });
  if (!snapshots) return snapshots.error();
  snapshots_ = std::move(*snapshots);
  auto predictions = dds::Reader<msg::RelocationPredictionPubSubType>::create(
      ctx, dds::topics::kPredictions, [this](msg::RelocationPrediction&& p) { on_prediction(p); });
  if (!predictions) return predictions.error();
  predictions_ = std::move(*predictions);
  auto states = dds::Reader<msg::GraphStatePubSubType>::create(
      ctx, dds::topics::kGraphStates, [this](msg::GraphState&&) { ++n_states_; });
  if (!states) return states.error();
  states_ = std::move(*states);
  auto rejects = dds::Reader<msg::RejectPubSubType>::create(
      ctx, dds::topics::kRejects, [this](msg::Reject&& r) {
        ++n_rejects_;
        spdlog::warn("reject by {}: {}: {}", r.service(), r.source(), r.reason());
      });
  if (!rejects) return rejects.error();
  rejects_ = std::move(*rejects);
  return ok_status();
}

void Watcher::on_sample_event(const msg::SessionEvent& event) {
  if (event.kind() == msg::TRAIN_END) {
    spdlog::info("session {} ({}): {} training days streamed, {} training samples", event.session(),
                 event.household(), event.n_train_days(), event.n_items());
  } else if (event.kind() == msg::SESSION_END) {
    ++n_sessions_streamed_;
  }
}

void Watcher::on_progress(const msg::TrainingProgress& progress) {
  if (progress.epoch() == progress.n_epochs() || progress.epoch() % 10 == 0) {
    spdlog::info("train: session {} epoch {}/{} loss {:.4f}, ETA {:.0f} s", progress.session(),
                 progress.epoch(), progress.n_epochs(), progress.loss(), progress.eta_seconds());
  }
}

void Watcher::on_snapshot(const msg::ModelSnapshot& snapshot) {
  newest_model_ = std::max(newest_model_.load(), snapshot.version());
  spdlog::info("model version {} ({} after session {}, trained in {:.1f} s)", snapshot.version(),
               snapshot.strategy(), snapshot.session(), snapshot.train_seconds());
}

std::string Watcher::node_name(std::int32_t index) const {
  if (index < 0 || index >= vocabulary_.size()) return "?";
  return vocabulary_.node(index).class_name;
}

void Watcher::on_prediction(const msg::RelocationPrediction& prediction) {
  ++n_predictions_;
  if (prediction.model_version() == 0 || prediction.relocations().empty()) return;
  std::lock_guard lock(print_mutex_);
  if (prediction.model_version() != printed_for_model_) {
    printed_for_model_ = prediction.model_version();
    n_printed_ = 0;
  }
  if (n_printed_ >= predictions_per_model_) return;
  ++n_printed_;
  std::string line =
      fmt::format("predict (model v{}) {} test day {} {}:", prediction.model_version(),
                  prediction.household(), prediction.day(), clock_time(prediction.time_min()));
  const auto& moves = prediction.relocations();
  for (std::size_t i = 0; i < std::min<std::size_t>(moves.size(), 4); ++i) {
    const msg::ObjectRelocation& move = moves[i];
    line += fmt::format(" {} {} -> {} in {:.0f} min (p={:.2f});", node_name(move.node()),
                        node_name(move.from_node()), node_name(move.to_node()),
                        move.minutes_ahead(), move.probability());
  }
  if (moves.size() > 4) line += fmt::format(" and {} more", moves.size() - 4);
  spdlog::info("{}", line);
}

}  // namespace streak::launch
