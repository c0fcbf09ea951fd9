// SPDX-License-Identifier: Apache-2.0
// Sample storage, training-set publication and memory curation (see buffer_service.hpp).
#include "buffer_service.hpp"

#include <algorithm>
#include <cmath>

#include <spdlog/spdlog.h>

#include "streak/dds/wire.hpp"
#include "streak/learn/curation.hpp"
#include "streak/learn/training_set.hpp"
#include "streak/model/gtm.hpp"
#include "streak/scene/dataset.hpp"

namespace streak::services {
namespace {

std::vector<learn::SessionSample> keyed(const std::vector<store::StoredSample>& stored) {
  std::vector<learn::SessionSample> out;
  out.reserve(stored.size());
  for (const auto& each : stored) out.push_back({each.key, &each.sample});
  return out;
}

}  // namespace

Result<std::unique_ptr<BufferService>> BufferService::create(dds::ServiceContext& ctx,
                                                             const BufferServiceConfig& config) {
  if (auto valid = learn::validate_buffer_config(config.buffer); !valid) return valid.error();
  if (config.chunk_size == 0) return make_error(ErrorCode::kConfig, "--chunk-size must be > 0");
  std::unique_ptr<BufferService> self(new BufferService(ctx, config));
  auto source = scene::DatasetSource::open(config.data_dir);
  if (!source) return source.error();
  self->n_nodes_ = source->vocabulary().size();
  auto store = store::BufferStore::open(config.db_path, self->n_nodes_, config.initialise_empty_db);
  if (!store) return store.error();
  self->store_ = std::move(*store);
  auto next_seq = self->store_->stream_next_seq();
  if (!next_seq) return next_seq.error();
  self->stream_next_seq_ = *next_seq;

  dds::Endpoints& io = self->endpoints_;
  io.writer(dds::topics::kTrainingSets, self->training_sets_);
  io.position_publisher(dds::topics::kBufferPosition, 0, self->position_);
  io.status_reporter(self->status_);
  io.reader(dds::topics::kSamples, self->samples_, self->inbox_);
  io.reader(dds::topics::kSampleEvents, self->events_, self->inbox_);
  io.reader(dds::topics::kSampleFeatures, self->features_, self->inbox_);
  if (!io.status()) return io.status().error();
  return self;
}

BufferService::BufferService(dds::ServiceContext& ctx, const BufferServiceConfig& config)
    : endpoints_(ctx, "buffer"), config_(config) {}

Status BufferService::run(const std::atomic<bool>& stop) {
  status_->heartbeat(msg::STATE_RUNNING, "starting", true);
  spdlog::info("buffer: {} ({} strategy, {} rule, beta {}, {} selection)", config_.db_path,
               learn::strategy_name(config_.strategy), learn::buffer_rule_name(config_.buffer.rule),
               config_.buffer.beta, learn::selection_rule_name(config_.buffer.selection));
  // A restart continues from the database. A training set published before the restart may not
  // have reached the trainer (the writer's history died with the old process): send it again;
  // the trainer ignores a set it already trained on.
  if (auto published = position_->publish(stream_next_seq_); !published) return published;
  auto sessions = store_->sessions();
  if (!sessions) return sessions.error();
  for (const store::SessionRecord& session : *sessions) {
    if (session.state != store::SessionState::kSetPublished) continue;
    if (auto published = publish_training_set(session); !published) return published;
  }
  if (auto advanced = advance(); !advanced) return advanced;
  std::vector<Item> batch;
  while (!stop) {
    auto item = inbox_.pop(std::chrono::milliseconds(100));
    if (!item) {
      status_->heartbeat(msg::STATE_IDLE, "");
      continue;
    }
    batch.push_back(std::move(*item));
    // Everything already waiting goes into the same transaction.
    while (batch.size() < 4096) {
      auto more = inbox_.pop(std::chrono::milliseconds(0));
      if (!more) break;
      batch.push_back(std::move(*more));
    }
    if (auto stored = store_batch(batch); !stored) return stored;
    batch.clear();
    if (auto advanced = advance(); !advanced) return advanced;
    status_->heartbeat(msg::STATE_BUSY, fmt::format("{} samples stored", n_stored_));
  }
  endpoints_.drain();
  spdlog::info("buffer: {} samples stored, {} redeliveries ignored, {} rejected", n_stored_,
               n_duplicates_, status_->n_rejected());
  status_->heartbeat(msg::STATE_STOPPING, "done", true);
  return ok_status();
}

Status BufferService::store_batch(std::vector<Item>& batch) {
  auto transaction = store::Transaction::begin(store_->database());
  if (!transaction) return transaction.error();
  bool advanced = false;
  for (const Item& item : batch) {
    if (auto stored = store_item(item); !stored) return stored;
    // A rejected item is consumed too: the graph will not send it differently.
    advanced = take_seq(stream_seq(item)) || advanced;
  }
  if (advanced) {
    if (auto set = store_->set_stream_next_seq(stream_next_seq_); !set) return set;
  }
  if (auto committed = transaction->commit(); !committed) return committed;
  return advanced ? position_->publish(stream_next_seq_) : ok_status();
}

std::uint64_t BufferService::stream_seq(const Item& item) {
  if (const auto* sample = std::get_if<msg::TrainingSample>(&item)) return sample->seq();
  if (const auto* event = std::get_if<msg::SessionEvent>(&item)) return event->seq();
  return 0;
}

bool BufferService::take_seq(std::uint64_t seq) {
  // A seq far beyond the prefix is not the graph's (the graph stays within its window).
  constexpr std::uint64_t kMaxAhead = std::uint64_t{1} << 20;
  if (seq < stream_next_seq_ || seq - stream_next_seq_ > kMaxAhead) return false;
  committed_ahead_.insert(seq);
  const std::uint64_t before = stream_next_seq_;
  while (!committed_ahead_.empty() && *committed_ahead_.begin() == stream_next_seq_) {
    committed_ahead_.erase(committed_ahead_.begin());
    ++stream_next_seq_;
  }
  return stream_next_seq_ != before;
}

Status BufferService::store_item(const Item& item) {
  status_->count_received();
  if (const auto* message = std::get_if<msg::TrainingSample>(&item)) {
    const std::string source =
        fmt::format("{} session {} day {} sample {}", message->household(), message->session(),
                    message->day(), message->index_in_day());
    auto sample = dds::from_msg(*message, static_cast<std::size_t>(n_nodes_));
    if (!sample) {
      status_->reject(dds::topics::kSamples.name, source, sample.error().message);
      return ok_status();
    }
    if (Status known = check_household(message->session(), message->household()); !known) {
      status_->reject(dds::topics::kSamples.name, source, known.error().message);
      return ok_status();
    }
    if (auto upserted = store_->upsert_session(message->session(), message->household());
        !upserted) {
      return upserted;
    }
    store::StoredSample stored;
    stored.key = {message->session(), message->day(),
                  static_cast<std::int32_t>(message->index_in_day())};
    stored.split = message->split() == 0 ? scene::Split::kTrain : scene::Split::kTest;
    stored.sample = std::move(*sample);
    auto inserted = store_->insert_sample(stored);
    if (!inserted) return inserted.error();
    (*inserted ? n_stored_ : n_duplicates_)++;
    return ok_status();
  }
  if (const auto* event = std::get_if<msg::SessionEvent>(&item)) {
    const std::string source =
        fmt::format("{} session {} seq {}", event->household(), event->session(), event->seq());
    Status valid = dds::check_session_event(*event);
    if (valid) valid = check_household(event->session(), event->household());
    if (!valid) {
      status_->reject(dds::topics::kSampleEvents.name, source, valid.error().message);
      return ok_status();
    }
    if (event->kind() == msg::SESSION_BEGIN) {
      return store_->upsert_session(event->session(), event->household());
    }
    if (event->kind() == msg::TRAIN_END) {
      if (auto upserted = store_->upsert_session(event->session(), event->household()); !upserted) {
        return upserted;
      }
      return store_->set_expected(event->session(), event->n_items());
    }
    return ok_status();
  }
  const auto& features = std::get<msg::SampleFeatures>(item);
  for (const msg::SampleFeature& row : features.features()) {
    std::string reason;
    if (row.feature().size() != static_cast<std::size_t>(model::kFeatureLength)) {
      reason = fmt::format("feature of length {}, expected {}", row.feature().size(),
                           model::kFeatureLength);
    } else if (const auto bad = std::find_if(row.feature().begin(), row.feature().end(),
                                             [](float v) { return !std::isfinite(v); });
               bad != row.feature().end()) {
      // A NaN would sort anywhere in the curation ranking.
      reason = fmt::format("feature value {} is not finite", bad - row.feature().begin());
    }
    if (!reason.empty()) {
      status_->reject(dds::topics::kSampleFeatures.name,
                      fmt::format("session {} sample ({}, {}, {})", features.session(),
                                  row.source_session(), row.day(), row.index_in_day()),
                      reason);
      continue;
    }
    const learn::SampleKey key{row.source_session(), row.day(),
                               static_cast<std::int32_t>(row.index_in_day())};
    if (auto stored = store_->insert_feature(features.session(), key, row.feature()); !stored) {
      return stored;
    }
  }
  return ok_status();
}

Status BufferService::check_household(std::int32_t session, const std::string& household) {
  auto stored = store_->household_of(session);
  if (!stored) return stored.error();
  if (*stored && **stored != household) {
    return make_error(ErrorCode::kValidation, "session {} is {}'s, not {}'s", session, **stored,
                      household);
  }
  return ok_status();
}

Status BufferService::advance() {
  auto sessions = store_->sessions();
  if (!sessions) return sessions.error();
  const bool streak = config_.strategy == learn::Strategy::kStreak;
  bool previous_done = true;
  for (store::SessionRecord& session : *sessions) {
    if (!previous_done) break;
    if (session.state == store::SessionState::kReceiving) {
      auto n = store_->count_samples(session.session, scene::Split::kTrain);
      if (!n) return n.error();
      if (!session.n_train_expected || *n != *session.n_train_expected) break;
      spdlog::info("buffer: session {} ({}) complete: {} training samples", session.session,
                   session.household, *n);
      if (auto set = store_->set_state(session.session, store::SessionState::kComplete); !set) {
        return set;
      }
      session.state = store::SessionState::kComplete;
    }
    if (session.state == store::SessionState::kComplete) {
      if (auto published = publish_training_set(session); !published) return published;
      if (auto set = store_->set_state(session.session, store::SessionState::kSetPublished); !set) {
        return set;
      }
      session.state = store::SessionState::kSetPublished;
    }
    if (session.state == store::SessionState::kSetPublished && streak) {
      previous_done = false;
      if (auto curated = curate(session.session); !curated) return curated;
      auto after = store_->sessions();
      if (!after) return after.error();
      for (const auto& record : *after) {
        if (record.session == session.session) {
          previous_done = record.state == store::SessionState::kCurated;
        }
      }
    }
  }
  return ok_status();
}

Status BufferService::publish_training_set(const store::SessionRecord& session) {
  const std::int32_t k = session.session;
  const learn::Strategy strategy = config_.strategy;
  auto fresh = store_->load_samples(k, scene::Split::kTrain);
  if (!fresh) return fresh.error();
  std::vector<learn::MemorySample> memory;
  if (learn::TrainingSet::draws_on_memory(strategy)) {
    auto loaded = learn::load_all(*store_);
    if (!loaded) return loaded.error();
    memory = std::move(*loaded);
  }
  std::vector<std::vector<store::StoredSample>> past_stored;
  std::vector<std::vector<learn::SessionSample>> past_sessions;
  if (learn::TrainingSet::draws_on_past_sessions(strategy)) {
    for (std::int32_t j = 0; j < k; ++j) {
      auto old = store_->load_samples(j, scene::Split::kTrain);
      if (!old) return old.error();
      past_stored.push_back(std::move(*old));
      past_sessions.push_back(keyed(past_stored.back()));
    }
  }
  const std::vector<learn::SessionSample> entries =
      learn::TrainingSet::compose(strategy, keyed(*fresh), past_sessions, memory).all();
  const auto n_replay = static_cast<std::uint32_t>(entries.size() - fresh->size());
  const auto n_chunks =
      static_cast<std::uint32_t>((entries.size() + config_.chunk_size - 1) / config_.chunk_size);
  for (std::uint32_t chunk = 0; chunk < n_chunks; ++chunk) {
    msg::TrainingSet message;
    message.session(k);
    message.household(session.household);
    message.chunk(chunk);
    message.n_chunks(n_chunks);
    message.n_samples(static_cast<std::uint32_t>(entries.size()));
    message.n_replay(n_replay);
    const std::size_t end = std::min<std::size_t>(entries.size(), (chunk + 1) * config_.chunk_size);
    for (std::size_t i = chunk * config_.chunk_size; i < end; ++i) {
      msg::WeightedSample sample;
      sample.source_session(entries[i].key.session);
      sample.day(entries[i].key.day);
      sample.index_in_day(static_cast<std::uint32_t>(entries[i].key.index));
      sample.weight(entries[i].weight);
      sample.time_min(entries[i].sample->time_min);
      sample.before(dds::to_wire(entries[i].sample->before));
      sample.after(dds::to_wire(entries[i].sample->after));
      message.samples().push_back(std::move(sample));
    }
    if (auto written = training_sets_->write(message); !written) return written;
    status_->count_published();
  }
  spdlog::info(
      "buffer: training set of session {} published: {} samples ({} new, {} replay) in "
      "{} chunks",
      k, entries.size(), fresh->size(), n_replay, n_chunks);
  return ok_status();
}

Status BufferService::curate(std::int32_t session) {
  auto fresh = store_->load_samples(session, scene::Split::kTrain);
  if (!fresh) return fresh.error();
  auto memory = learn::load_all(*store_);
  if (!memory) return memory.error();
  const auto expected = static_cast<std::int64_t>(fresh->size() + memory->size());
  auto n_features = store_->count_features(session);
  if (!n_features) return n_features.error();
  if (*n_features < expected) return ok_status();  // the trainer has not sent them all yet

  const std::vector<learn::SessionSample> new_samples = keyed(*fresh);
  const learn::BufferCurator::FeatureSource from_trainer =
      [this, session](std::span<const learn::SampleKey> keys,
                      std::span<const scene::Sample* const>) {
        return store_->load_features(session,
                                     std::vector<learn::SampleKey>(keys.begin(), keys.end()));
      };
  auto transaction = store::Transaction::begin(store_->database());
  if (!transaction) return transaction.error();
  store_->set_rebuild_session(session);
  learn::BufferCurator curator(*store_, config_.buffer, config_.seed);
  auto report = curator.rebuild(from_trainer, session, new_samples);
  if (!report) return report.error();
  if (auto set = store_->set_state(session, store::SessionState::kCurated); !set) return set;
  if (auto committed = transaction->commit(); !committed) return committed;
  std::string sizes;
  for (const auto& row : report->sessions) sizes += fmt::format(" D{}:{}", row.session, row.n_kept);
  spdlog::info("buffer: memory after session {}: {} samples ({} )", session, report->n_kept, sizes);
  return ok_status();
}

}  // namespace streak::services
