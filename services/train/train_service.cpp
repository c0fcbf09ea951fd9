// SPDX-License-Identifier: Apache-2.0
// Session-by-session training over DDS (see train_service.hpp).
#include "train_service.hpp"

#include <algorithm>
#include <regex>

#include <spdlog/spdlog.h>

#include "streak/dds/model_version.hpp"
#include "streak/dds/wire.hpp"
#include "streak/learn/curation.hpp"
#include "streak/learn/model_mask.hpp"
#include "streak/learn/strategy_checkpoint.hpp"
#include "streak/model/kernel_isa.hpp"
#include "streak/model/param_layout.hpp"
#include "streak/scene/dataset.hpp"

namespace streak::services {
namespace fs = std::filesystem;

Result<std::unique_ptr<TrainService>> TrainService::create(dds::ServiceContext& ctx,
                                                           const TrainServiceConfig& config) {
  if (auto valid = learn::validate_training_config(config.training); !valid) return valid.error();
  auto source = scene::DatasetSource::open(config.data_dir);
  if (!source) return source.error();
  std::unique_ptr<TrainService> self(new TrainService(ctx, config));
  self->n_nodes_ = source->vocabulary().size();
  self->learner_ =
      std::make_unique<learn::Learner>(learn::model_mask(source->vocabulary()), config.training);
  std::error_code error;
  fs::create_directories(config.checkpoint_dir, error);
  if (error) {
    return make_error(ErrorCode::kIo, "{}: cannot create: {}", config.checkpoint_dir.string(),
                      error.message());
  }
  dds::Endpoints& io = self->endpoints_;
  io.writer(dds::topics::kModelSnapshots, self->snapshots_);
  io.writer(dds::topics::kSampleFeatures, self->features_);
  io.writer(dds::topics::kTrainingProgress, self->progress_);
  io.status_reporter(self->status_);
  if (!io.status()) return io.status().error();
  if (auto resumed = self->resume_from_checkpoint(); !resumed) return resumed.error();
  io.reader(dds::topics::kTrainingSets, self->sets_, self->inbox_);
  if (!io.status()) return io.status().error();
  return self;
}

TrainService::TrainService(dds::ServiceContext& ctx, const TrainServiceConfig& config)
    : endpoints_(ctx, "train"), config_(config) {}

Status TrainService::resume_from_checkpoint() {
  // The newest session_K.json (K = last completed session) holds everything to continue.
  std::int32_t newest = -1;
  const std::regex name(R"(session_(\d+)\.json)");
  for (const auto& entry : fs::directory_iterator(config_.checkpoint_dir)) {
    std::smatch match;
    const std::string file = entry.path().filename().string();
    if (std::regex_match(file, match, name)) newest = std::max(newest, std::stoi(match[1]));
  }
  if (newest < 0) return ok_status();
  const fs::path base = config_.checkpoint_dir / fmt::format("session_{}", newest);
  auto checkpoint = learn::load_strategy_checkpoint(base);
  if (!checkpoint) return checkpoint.error();
  if (auto restored = learner_->restore(*checkpoint); !restored) {
    return make_error(restored.error().code, "{}: {}", base.string(), restored.error().message);
  }
  spdlog::info("train: resumed from {} (session {} done)", base.string(), newest);
  return publish_snapshot(0.0);
}

Status TrainService::run(const std::atomic<bool>& stop) {
  status_->heartbeat(msg::STATE_RUNNING, "waiting for training sets", true);
  spdlog::info("train: {} strategy, {} epochs, lambda {}, seed {}; next session {}; GTM kernels {}",
               learn::strategy_name(config_.training.strategy), config_.training.n_epochs,
               config_.training.consolidation.lambda, config_.training.seed,
               learner_->n_completed_sessions(), model::kernel_isa());
  while (!stop) {
    auto chunk = inbox_.pop(std::chrono::milliseconds(100));
    if (!chunk) {
      status_->heartbeat(msg::STATE_IDLE, "");
      continue;
    }
    receive(std::move(*chunk));
    if (auto resent = resend_features(); !resent) return resent;
    while (!stop) {
      const std::int32_t next = learner_->n_completed_sessions();
      auto ready = pending_.find(next);
      if (ready == pending_.end() || !ready->second.complete()) break;
      auto set = assemble(next, ready->second);
      forget(ready->second);
      pending_.erase(ready);
      if (!set) {
        status_->reject(dds::topics::kTrainingSets.name, fmt::format("session {}", next),
                        set.error().message);
        continue;
      }
      if (auto trained = train(next, *set); !trained) return trained;
    }
  }
  endpoints_.drain();
  spdlog::info("train: {} sessions trained", learner_->n_completed_sessions());
  status_->heartbeat(msg::STATE_STOPPING, "done", true);
  return ok_status();
}

void TrainService::receive(msg::TrainingSet&& chunk) {
  status_->count_received();
  const std::int32_t session = chunk.session();
  const std::string source = fmt::format("session {} chunk {}", session, chunk.chunk());
  if (chunk.n_chunks() == 0 || chunk.chunk() >= chunk.n_chunks()) {
    status_->reject(dds::topics::kTrainingSets.name, source, "chunk index out of range");
    return;
  }
  // A set for a session trained before is a redelivery (after a restart of either side): only the
  // newest one matters, to send its features again in case the buffer did not get them.
  const std::int32_t completed = learner_->n_completed_sessions();
  if (session < completed - 1) return;
  // Partial sets of sessions trained since (a redelivery cut short) will never complete.
  for (auto old = pending_.begin(); old != pending_.end() && old->first < completed - 1;) {
    forget(old->second);
    old = pending_.erase(old);
  }
  // What waits is bounded: a forged flood of far sessions, huge chunk counts or samples is
  // refused with the reason, as no genuine buffer sends one.
  std::string refused;
  if (std::int64_t{session} >= std::int64_t{completed} + kMaxQueuedSessions) {
    refused =
        fmt::format("more than {} sessions ahead of the {} trained", kMaxQueuedSessions, completed);
  } else if (chunk.n_chunks() > kMaxChunks) {
    refused = fmt::format("{} chunks, more than {}", chunk.n_chunks(), kMaxChunks);
  } else if (n_pending_samples_ + chunk.samples().size() > kMaxPendingSamples) {
    refused = fmt::format("the sets waiting already hold {} samples (at most {})",
                          n_pending_samples_, kMaxPendingSamples);
  }
  if (!refused.empty()) {
    status_->reject(dds::topics::kTrainingSets.name, source, refused);
    return;
  }
  PendingSet& pending = pending_[session];
  if (pending.n_chunks != chunk.n_chunks()) {
    // A republished set replaces a partial one.
    forget(pending);
    pending.n_chunks = chunk.n_chunks();
  }
  const std::uint32_t index = chunk.chunk();
  if (const auto replaced = pending.chunks.find(index); replaced != pending.chunks.end()) {
    n_pending_samples_ -= replaced->second.samples().size();
  }
  n_pending_samples_ += chunk.samples().size();
  pending.chunks[index] = std::move(chunk);
  if (pending.complete()) {
    spdlog::info("train: training set of session {} received ({} chunks){}", session,
                 pending.n_chunks, session > learner_->n_completed_sessions() ? ", queued" : "");
  }
}

void TrainService::forget(PendingSet& pending) {
  for (const auto& [index, chunk] : pending.chunks) n_pending_samples_ -= chunk.samples().size();
  pending = PendingSet{};
}

Status TrainService::resend_features() {
  const std::int32_t last = learner_->n_completed_sessions() - 1;
  auto done = pending_.find(last);
  if (last < 0 || done == pending_.end() || !done->second.complete()) return ok_status();
  auto set = assemble(last, done->second);
  forget(done->second);
  pending_.erase(done);
  if (!set || config_.training.strategy != learn::Strategy::kStreak) return ok_status();
  spdlog::info("train: features of session {} sent again", last);
  return publish_features(last, *set);
}

Result<TrainService::SessionSet> TrainService::assemble(std::int32_t session,
                                                        const PendingSet& pending) const {
  SessionSet set;
  set.household = pending.chunks.begin()->second.household();
  std::size_t n = 0;
  for (const auto& [index, chunk] : pending.chunks) n += chunk.samples().size();
  set.samples.reserve(n);  // SessionSample points into it: no reallocation below
  for (const auto& [index, chunk] : pending.chunks) {
    for (const msg::WeightedSample& weighted : chunk.samples()) {
      auto before = dds::from_wire(weighted.before(), static_cast<std::size_t>(n_nodes_));
      auto after = dds::from_wire(weighted.after(), static_cast<std::size_t>(n_nodes_));
      if (!before || !after) {
        return make_error(ErrorCode::kValidation, "sample ({}, {}, {}): {}",
                          weighted.source_session(), weighted.day(), weighted.index_in_day(),
                          (!before ? before.error() : after.error()).message);
      }
      set.samples.push_back(
          scene::Sample{weighted.time_min(), std::move(*before), std::move(*after)});
      set.keys.push_back({weighted.source_session(), weighted.day(),
                          static_cast<std::int32_t>(weighted.index_in_day())});
      set.weights.push_back(weighted.weight());
    }
  }
  std::vector<learn::SessionSample> received;
  received.reserve(set.samples.size());
  for (std::size_t i = 0; i < set.samples.size(); ++i) {
    received.push_back({set.keys[i], &set.samples[i], set.weights[i]});
  }
  set.split = learn::TrainingSet::split(session, received);
  if (set.split.fresh.empty()) {
    return make_error(ErrorCode::kValidation, "training set without samples of session {}",
                      session);
  }
  return set;
}

Status TrainService::train(std::int32_t session, const SessionSet& set) {
  spdlog::info("train: session {}: {} new + {} other samples, {} epochs", session,
               set.split.fresh.size(), set.split.others.size(), config_.training.n_epochs);
  status_->heartbeat(msg::STATE_BUSY, fmt::format("training session {}", session), true);
  const auto report = [this, session](const learn::EpochProgress& p) {
    spdlog::info("train: session {} epoch {}/{} loss {:.4f} ({:.0f} samples/s, ETA {:.0f} s)",
                 session, p.epoch + 1, p.n_epochs, p.mean_loss, p.samples_per_s, p.eta_s);
    msg::TrainingProgress progress;
    progress.session(session);
    progress.epoch(static_cast<std::uint32_t>(p.epoch + 1));
    progress.n_epochs(static_cast<std::uint32_t>(p.n_epochs));
    progress.n_samples(static_cast<std::uint32_t>(p.n_samples));
    progress.loss(p.mean_loss);
    progress.elapsed_seconds(p.elapsed_s);
    progress.eta_seconds(p.eta_s);
    progress.state("training");
    (void)progress_->write(progress, std::chrono::seconds(1));
  };
  const learn::SessionOutcome outcome = learner_->train(set.split.fresh, set.split.others, report);
  auto checkpoint = learner_->checkpoint();
  if (!checkpoint) return checkpoint.error();
  checkpoint->metadata["train_seconds"] = outcome.training.seconds;
  checkpoint->metadata["household"] = set.household;
  const fs::path base = config_.checkpoint_dir / fmt::format("session_{}", session);
  if (auto saved = learn::save_strategy_checkpoint(base, *checkpoint); !saved) return saved;
  spdlog::info("train: session {} done in {:.1f} s, checkpoint {}", session,
               outcome.training.seconds, base.string());
  if (config_.training.strategy == learn::Strategy::kStreak) {
    if (auto published = publish_features(session, set); !published) return published;
  }
  return publish_snapshot(outcome.training.seconds);
}

Status TrainService::publish_features(std::int32_t session, const SessionSet& set) {
  const std::vector<learn::SessionSample> all = set.split.all();
  const Eigen::MatrixXf features = learn::sample_features(learner_->model(), all);
  const auto n = static_cast<std::uint32_t>(all.size());
  const std::uint32_t n_chunks = (n + config_.feature_chunk_size - 1) / config_.feature_chunk_size;
  for (std::uint32_t chunk = 0; chunk < n_chunks; ++chunk) {
    msg::SampleFeatures message;
    message.session(session);
    message.chunk(chunk);
    message.n_chunks(n_chunks);
    message.n_features(n);
    const std::uint32_t end = std::min(n, (chunk + 1) * config_.feature_chunk_size);
    for (std::uint32_t i = chunk * config_.feature_chunk_size; i < end; ++i) {
      msg::SampleFeature row;
      row.source_session(all[i].key.session);
      row.day(all[i].key.day);
      row.index_in_day(static_cast<std::uint32_t>(all[i].key.index));
      const auto column = features.col(static_cast<Eigen::Index>(i));
      row.feature(std::vector<float>(column.data(), column.data() + column.size()));
      message.features().push_back(std::move(row));
    }
    if (auto written = features_->write(message); !written) return written;
  }
  status_->count_published(n_chunks);
  return ok_status();
}

Status TrainService::publish_snapshot(double train_seconds) {
  msg::ModelSnapshot snapshot;
  const std::int32_t session = learner_->n_completed_sessions() - 1;
  snapshot.version(static_cast<std::uint32_t>(dds::model_version_for(session)));
  snapshot.session(session);
  snapshot.strategy(learn::strategy_name(config_.training.strategy));
  snapshot.n_nodes(static_cast<std::uint32_t>(n_nodes_));
  snapshot.hidden(static_cast<std::uint32_t>(model::kHidden));
  const auto& params = learner_->model().params();
  snapshot.parameters(std::vector<float>(params.data(), params.data() + params.size()));
  snapshot.train_seconds(train_seconds);
  if (auto written = snapshots_->write(snapshot); !written) return written;
  status_->count_published();
  spdlog::info("train: model version {} published", snapshot.version());
  return ok_status();
}

}  // namespace streak::services
