// SPDX-License-Identifier: Apache-2.0
// Observations -> grid ticks and samples (see graph_service.hpp).
#include "graph_service.hpp"

#include <spdlog/spdlog.h>

#include "streak/dds/wire.hpp"
#include "streak/scene/delta.hpp"
#include "streak/scene/event_log.hpp"

namespace streak::services {

Result<std::unique_ptr<GraphService>> GraphService::create(dds::ServiceContext& ctx,
                                                           const GraphConfig& config) {
  if (config.dt_min <= 0.0) return make_error(ErrorCode::kConfig, "--dt must be > 0");
  std::unique_ptr<GraphService> self(new GraphService(ctx, config));
  auto source = scene::DatasetSource::open(config.data_dir, config.form);
  if (!source) return source.error();
  self->source_ = std::make_unique<scene::DatasetSource>(std::move(*source));

  auto states = dds::Writer<msg::GraphStatePubSubType>::create(ctx, dds::topics::kGraphStates);
  if (!states) return states.error();
  self->states_ = std::move(*states);
  auto deltas = dds::Writer<msg::GraphDeltaPubSubType>::create(ctx, dds::topics::kGraphDeltas);
  if (!deltas) return deltas.error();
  self->deltas_ = std::move(*deltas);
  auto samples = dds::Writer<msg::TrainingSamplePubSubType>::create(ctx, dds::topics::kSamples);
  if (!samples) return samples.error();
  self->samples_ = std::move(*samples);
  auto events = dds::Writer<msg::SessionEventPubSubType>::create(ctx, dds::topics::kSampleEvents);
  if (!events) return events.error();
  self->sample_events_ = std::move(*events);
  auto status = dds::StatusReporter::create(ctx, "graph");
  if (!status) return status.error();
  self->status_ = std::move(*status);

  GraphService* owner = self.get();
  auto observations = dds::Reader<msg::ObservationPubSubType>::create(
      ctx, dds::topics::kObservations,
      [owner](msg::Observation&& item) { owner->inbox_.push(std::move(item)); });
  if (!observations) return observations.error();
  self->observations_ = std::move(*observations);
  auto session_events = dds::Reader<msg::SessionEventPubSubType>::create(
      ctx, dds::topics::kSessionEvents,
      [owner](msg::SessionEvent&& item) { owner->inbox_.push(std::move(item)); });
  if (!session_events) return session_events.error();
  self->events_ = std::move(*session_events);
  return self;
}

GraphService::GraphService(dds::ServiceContext& ctx, const GraphConfig& config)
    : ctx_(ctx), config_(config) {}

Status GraphService::run(const std::atomic<bool>& stop) {
  if (auto ready = dds::await_readers(*states_, config_.state_readers, stop, *status_,
                                      "is streak-predict up?");
      !ready) {
    return ready;
  }
  status_->heartbeat(msg::STATE_RUNNING, "waiting for observations", true);
  while (!stop) {
    if (config_.exit_after_sessions > 0 && n_sessions_ended_ >= config_.exit_after_sessions) break;
    auto item = inbox_.pop(std::chrono::milliseconds(100));
    if (!item) {
      status_->heartbeat(msg::STATE_IDLE, household_);
      continue;
    }
    status_->count_received();
    if (!sequencer_.push(std::move(*item))) {
      status_->reject(dds::topics::kObservations.name, "seq", "duplicate seq ignored");
      continue;
    }
    while (auto next = sequencer_.pop()) {
      if (auto handled = handle(*next); !handled) return handled;
    }
    status_->heartbeat(msg::STATE_BUSY, household_);
  }
  samples_->wait_for_acknowledgments(std::chrono::seconds(30));
  sample_events_->wait_for_acknowledgments(std::chrono::seconds(30));
  states_->wait_for_acknowledgments(std::chrono::seconds(30));
  deltas_->wait_for_acknowledgments(std::chrono::seconds(30));
  std::uint64_t n_samples = 0;
  for (const auto& [name, counts] : counts_)
    n_samples += counts.n_train_samples + counts.n_test_samples;
  spdlog::info("graph: {} households, {} samples published, {} rejected", counts_.size(), n_samples,
               status_->n_rejected());
  status_->heartbeat(msg::STATE_STOPPING, "done", true);
  return ok_status();
}

Status GraphService::handle(const StreamItem& item) {
  if (const auto* event = std::get_if<msg::SessionEvent>(&item)) return on_event(*event);
  return on_observation(std::get<msg::Observation>(item));
}

Status GraphService::on_event(const msg::SessionEvent& event) {
  const std::string source = fmt::format("{} seq {}", event.household(), event.seq());
  if (Status valid = dds::check_session_event(event); !valid) {
    status_->reject(dds::topics::kSessionEvents.name, source, valid.error().message);
    return ok_status();
  }
  switch (event.kind()) {
    case msg::SESSION_BEGIN: {
      auto nodes = source_->household_nodes(event.household());
      if (!nodes) {
        status_->reject(dds::topics::kSessionEvents.name, source, nodes.error().message);
        household_.clear();
        return ok_status();
      }
      household_ = event.household();
      session_ = event.session();
      nodes_ = std::move(*nodes);
      home_.clear();
      HouseholdCounts& counts = counts_[household_];
      counts.session = session_;
      counts.n_train_days = event.n_train_days();
      counts.n_test_days = event.n_test_days();
      spdlog::info("graph: session {} = {}", session_, household_);
      return publish_sample_event(msg::SESSION_BEGIN);
    }
    case msg::DAY_BEGIN:
      if (household_.empty()) return ok_status();
      split_ = event.split() == 0 ? scene::Split::kTrain : scene::Split::kTest;
      day_index_ = event.day();
      day_ = std::make_unique<scene::DayAssembler>(source_->vocabulary(), nodes_,
                                                   event.first_time_min(), config_.dt_min);
      tick_ = 0;
      day_samples_ = 0;
      previous_tick_.clear();
      return publish_sample_event(msg::DAY_BEGIN);
    case msg::DAY_END: {
      if (!day_) return ok_status();
      auto steps = day_->finish(event.last_time_min());
      if (!steps) {
        status_->reject(dds::topics::kSessionEvents.name, source, steps.error().message);
      } else if (auto published = publish(std::move(*steps)); !published) {
        return published;
      }
      day_.reset();
      return publish_sample_event(msg::DAY_END);
    }
    case msg::TRAIN_END:
      if (household_.empty()) return ok_status();
      return publish_sample_event(msg::TRAIN_END);
    case msg::SESSION_END: {
      if (household_.empty()) return ok_status();
      const HouseholdCounts& counts = counts_[household_];
      spdlog::info(
          "graph: {} (session {}): {} train days, {} train samples; {} test days, {} "
          "test samples; {} ticks",
          household_, session_, counts.n_train_days, counts.n_train_samples, counts.n_test_days,
          counts.n_test_samples, counts.n_ticks);
      ++n_sessions_ended_;
      return publish_sample_event(msg::SESSION_END);
    }
  }
  return ok_status();
}

Status GraphService::on_observation(const msg::Observation& observation) {
  const std::string source = fmt::format("{} seq {}", observation.household(), observation.seq());
  if (!day_ || observation.household() != household_) {
    status_->reject(dds::topics::kObservations.name, source, "observation outside an open day");
    return ok_status();
  }
  auto row = dds::from_msg(observation);
  if (!row) {
    status_->reject(dds::topics::kObservations.name, source, row.error().message);
    return ok_status();
  }
  auto steps = day_->add(*row);
  if (!steps) {
    status_->reject(dds::topics::kObservations.name, source, steps.error().message);
    return ok_status();
  }
  return publish(std::move(*steps));
}

Status GraphService::publish(scene::AssembledSteps&& steps) {
  // The home locations are the first graph of the first training day (algorithm.md section 2).
  if (home_.empty() && split_ == scene::Split::kTrain && !day_->first_state().empty()) {
    home_ = day_->first_state();
  }
  HouseholdCounts& counts = counts_[household_];
  const std::uint8_t split = dds::split_octet(split_);
  for (scene::GridTick& tick : steps.ticks) {
    msg::GraphState state;
    state.household(household_);
    state.session(session_);
    state.split(split);
    state.day(day_index_);
    state.tick(tick_);
    state.time_min(tick.time_min);
    state.seq(++counts.n_ticks);
    state.parent(dds::to_wire(tick.state));
    if (auto written = states_->write(state); !written) return written;

    msg::GraphDelta delta;
    delta.household(household_);
    delta.session(session_);
    delta.split(split);
    delta.day(day_index_);
    delta.tick(tick_);
    delta.time_min(tick.time_min);
    delta.seq(counts.n_ticks);
    if (!previous_tick_.empty()) {
      const scene::Sample step{tick.time_min, previous_tick_, tick.state};
      const auto types = home_.empty() ? std::vector<scene::ChangeType>(tick.state.size())
                                       : scene::change_types(step, home_);
      for (const scene::NodeIndex node : scene::changed_nodes(previous_tick_, tick.state)) {
        msg::NodeChange change;
        change.node(node);
        change.old_parent(previous_tick_[static_cast<std::size_t>(node)]);
        change.new_parent(tick.state[static_cast<std::size_t>(node)]);
        change.change_type(static_cast<std::uint8_t>(types[static_cast<std::size_t>(node)]));
        delta.changes().push_back(change);
      }
    }
    if (auto written = deltas_->write(delta); !written) return written;
    status_->count_published(2);
    previous_tick_ = std::move(tick.state);
    ++tick_;
  }
  for (const scene::Sample& sample : steps.samples) {
    msg::TrainingSample message;
    message.household(household_);
    message.session(session_);
    message.split(split);
    message.day(day_index_);
    message.index_in_day(day_samples_++);
    message.seq(++seq_);
    message.time_min(sample.time_min);
    message.before(dds::to_wire(sample.before));
    message.after(dds::to_wire(sample.after));
    if (auto written = samples_->write(message); !written) return written;
    status_->count_published();
    (split_ == scene::Split::kTrain ? counts.n_train_samples : counts.n_test_samples)++;
  }
  return ok_status();
}

Status GraphService::publish_sample_event(msg::SessionEventKind kind) {
  const HouseholdCounts& counts = counts_[household_];
  msg::SessionEvent event;
  event.household(household_);
  event.session(session_);
  event.kind(kind);
  event.split(dds::split_octet(split_));
  event.day(day_index_);
  event.last_seq(seq_);
  event.seq(++seq_);
  event.n_items(kind == msg::DAY_END ? day_samples_
                                     : static_cast<std::uint32_t>(counts.n_train_samples));
  event.n_train_days(counts.n_train_days);
  event.n_test_days(counts.n_test_days);
  if (auto written = sample_events_->write(event); !written) return written;
  status_->count_published();
  return ok_status();
}

}  // namespace streak::services
