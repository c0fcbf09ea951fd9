// SPDX-License-Identifier: Apache-2.0
// Observations -> grid ticks and samples (see graph_service.hpp).
#include "graph_service.hpp"

#include <algorithm>
#include <random>
#include <thread>

#include <spdlog/spdlog.h>

#include "streak/core/atomic_max.hpp"
#include "streak/dds/wire.hpp"
#include "streak/scene/delta.hpp"
#include "streak/scene/event_log.hpp"

namespace streak::services {
namespace {

// New at every start, so ingest tells this run's positions from an earlier run's.
std::uint64_t new_run_id() {
  return std::random_device{}() ^
         static_cast<std::uint64_t>(std::chrono::steady_clock::now().time_since_epoch().count());
}

}  // namespace

Result<std::unique_ptr<GraphService>> GraphService::create(dds::ServiceContext& ctx,
                                                           const GraphConfig& config) {
  if (config.dt_min <= 0.0) return make_error(ErrorCode::kConfig, "--dt must be > 0");
  auto checkpoints = CheckpointLog::load(config.state_path);
  if (!checkpoints) return checkpoints.error();
  std::unique_ptr<GraphService> self(new GraphService(ctx, config, std::move(*checkpoints)));
  auto source = scene::DatasetSource::open(config.data_dir, config.form);
  if (!source) return source.error();
  self->source_ = std::make_unique<scene::DatasetSource>(std::move(*source));
  self->restore(self->checkpoints_.restart_point());

  dds::Endpoints& io = self->endpoints_;
  io.writer(dds::topics::kGraphStates, self->states_);
  io.writer(dds::topics::kGraphDeltas, self->deltas_);
  io.writer(dds::topics::kSamples, self->samples_);
  io.writer(dds::topics::kSampleEvents, self->sample_events_);
  // Last, so the shutdown drains it last: ingest ends once it reads that everything is
  // persisted, so the final position must reach it before this participant goes.
  io.position_publisher(dds::topics::kGraphPosition, new_run_id(), self->position_);
  io.status_reporter(self->status_);
  io.reader(dds::topics::kObservations, self->observations_, self->inbox_);
  io.reader(dds::topics::kSessionEvents, self->events_, self->inbox_);
  io.reader(dds::topics::kBufferPosition, self->buffer_position_,
            [owner = self.get()](msg::StreamPosition&& position) {
              raise_to(owner->buffer_next_seq_, position.next_seq());
            });
  io.reader(dds::topics::kPredictPosition, self->predict_position_,
            [owner = self.get()](msg::StreamPosition&& position) {
              raise_to(owner->predict_next_seq_, position.next_seq());
            });
  if (!io.status()) return io.status().error();
  return self;
}

GraphService::GraphService(dds::ServiceContext& ctx, const GraphConfig& config,
                           CheckpointLog checkpoints)
    : endpoints_(ctx, "graph"), config_(config), checkpoints_(std::move(checkpoints)) {}

void GraphService::restore(const GraphCheckpoint& c) {
  sequencer_ = Sequencer(c.next_seq);
  seq_ = c.sample_seq;
  state_seq_ = c.state_seq;
  household_ = c.household;
  session_ = c.session;
  home_ = c.home;
  split_ = c.split;
  day_index_ = c.day;
  n_sessions_ended_ = c.n_sessions_ended;
  counts_ = c.counts;
  day_.reset();
  if (!household_.empty()) {
    auto nodes = source_->household_nodes(household_);
    if (nodes) nodes_ = std::move(*nodes);
  }
  if (c.next_seq > 1) {
    spdlog::info("graph: resuming at ingest seq {} (session {} {}, sample seq {})", c.next_seq,
                 session_, household_, seq_);
  }
}

GraphCheckpoint GraphService::checkpoint() const {
  GraphCheckpoint c;
  c.next_seq = sequencer_.next_seq();
  c.sample_seq = seq_;
  c.state_seq = state_seq_;
  c.household = household_;
  c.session = session_;
  c.home = home_;
  c.split = split_;
  c.day = day_index_;
  c.n_sessions_ended = n_sessions_ended_;
  c.counts = counts_;
  return c;
}

ConsumerMarks GraphService::consumer_marks() const {
  // Without a window there is no such consumer to wait for.
  constexpr std::uint64_t kAll = std::numeric_limits<std::uint64_t>::max();
  // A consumer cannot have done what this run has not produced: a position past it (a wrong or
  // forged writer, or a run before a restart) counts only up to it.
  return {config_.sample_window == 0 ? kAll : std::min(buffer_next_seq_.load(), seq_ + 1),
          config_.state_window == 0 ? kAll : std::min(predict_next_seq_.load(), state_seq_ + 1)};
}

Status GraphService::persist() {
  if (day_) return ok_status();
  if (auto saved = checkpoints_.append(checkpoint(), consumer_marks()); !saved) return saved;
  return publish_position();
}

Status GraphService::prune_checkpoints() {
  auto pruned = checkpoints_.prune(consumer_marks());
  if (!pruned) return pruned.error();
  return *pruned ? publish_position() : ok_status();
}

Status GraphService::publish_position() {
  const GraphCheckpoint& restart = checkpoints_.restart_point();
  return position_->publish(restart.next_seq, restart.session, restart.household);
}

void GraphService::await_consumer(std::uint64_t seq, std::uint64_t window,
                                  const std::atomic<std::uint64_t>& done, const char* who) {
  if (window == 0) return;
  bool logged = false;
  while (seq >= done + window && !(stop_ != nullptr && *stop_)) {
    const std::string waiting =
        fmt::format("waiting for {} (seq {} out, done below {})", who, seq - 1, done.load());
    if (!logged) spdlog::info("graph: {}", waiting);
    logged = true;
    status_->heartbeat(msg::STATE_IDLE, waiting);
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

void GraphService::await_consumers(const std::atomic<bool>& stop) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  const auto finished = [this] {
    const ConsumerMarks done = consumer_marks();
    return done.samples_next_seq > seq_ && done.states_next_seq > state_seq_;
  };
  while (!stop && !finished() && std::chrono::steady_clock::now() < deadline) {
    status_->heartbeat(msg::STATE_IDLE,
                       fmt::format("waiting for streak-buffer to commit up to sample seq {} and "
                                   "streak-predict to answer up to state seq {}",
                                   seq_, state_seq_));
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  if (auto pruned = prune_checkpoints(); !pruned) {
    spdlog::warn("graph: {}", pruned.error().message);
  }
  if (!finished()) {
    spdlog::warn(
        "graph: the buffer committed sample seqs below {} of {}, the predictor answered state "
        "seqs below {} of {}; a restart regenerates from ingest seq {}",
        buffer_next_seq_.load(), seq_, predict_next_seq_.load(), state_seq_,
        checkpoints_.restart_point().next_seq);
  }
}

void GraphService::report_gap() {
  if (sequencer_.n_waiting() == 0) {
    last_progress_ = std::chrono::steady_clock::now();
    gap_reported_ = false;
    return;
  }
  if (std::chrono::steady_clock::now() - last_progress_ < std::chrono::seconds(5)) return;
  const std::string waiting = fmt::format("waiting for ingest seq {} ({} later items held)",
                                          sequencer_.next_seq(), sequencer_.n_waiting());
  if (!gap_reported_) spdlog::warn("graph: {}", waiting);
  gap_reported_ = true;
  status_->heartbeat(msg::STATE_IDLE, waiting);
}

Status GraphService::run(const std::atomic<bool>& stop) {
  // Where the stream continues, at once: ingest waits for it.
  if (auto published = publish_position(); !published) return published;
  if (auto ready = dds::await_readers(*states_, config_.state_readers, stop, *status_,
                                      "is streak-predict up?");
      !ready) {
    return ready;
  }
  stop_ = &stop;
  last_progress_ = std::chrono::steady_clock::now();
  status_->heartbeat(msg::STATE_RUNNING, "waiting for observations", true);
  std::uint64_t n_redelivered = 0;
  while (!stop) {
    if (config_.exit_after_sessions > 0 && n_sessions_ended_ >= config_.exit_after_sessions) break;
    if (auto pruned = prune_checkpoints(); !pruned) return pruned;
    auto item = inbox_.pop(std::chrono::milliseconds(100));
    if (!item) {
      report_gap();
      if (!gap_reported_) status_->heartbeat(msg::STATE_IDLE, household_);
      continue;
    }
    status_->count_received();
    // After a restart ingest resends from the checkpoint: what it had sent before is known.
    if (!sequencer_.push(std::move(*item))) {
      ++n_redelivered;
      continue;
    }
    while (auto next = sequencer_.pop()) {
      last_progress_ = std::chrono::steady_clock::now();
      if (auto handled = handle(*next); !handled) return handled;
      if (auto persisted = persist(); !persisted) return persisted;
    }
    report_gap();
    status_->heartbeat(msg::STATE_BUSY, household_);
  }
  await_consumers(stop);
  endpoints_.drain();
  std::uint64_t n_samples = 0;
  for (const auto& [name, counts] : counts_)
    n_samples += counts.n_train_samples + counts.n_test_samples;
  spdlog::info(
      "graph: {} households, {} samples published, {} rejected, {} redelivered items ignored",
      counts_.size(), n_samples, status_->n_rejected(), n_redelivered);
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
      // A live household has a session every few days: each counts its own samples (TRAIN_END's
      // n_items, which the buffer waits for).
      if (counts.session != session_) counts = HouseholdCounts{};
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
      } else if (auto published = publish(std::move(*steps), /*ends_day=*/true); !published) {
        return published;
      }
      day_.reset();
      return publish_sample_event(msg::DAY_END);
    }
    case msg::TIME_ADVANCE: {  // live mode: the robot's clock made the ticks before it final
      if (!day_) return ok_status();
      auto steps = day_->advance(event.last_time_min());
      if (!steps) {
        status_->reject(dds::topics::kSessionEvents.name, source, steps.error().message);
        return ok_status();
      }
      return publish(std::move(*steps));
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

Status GraphService::publish(scene::AssembledSteps&& steps, bool ends_day) {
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
    ++counts.n_ticks;
    await_consumer(state_seq_ + 1, config_.state_window, predict_next_seq_, "streak-predict");
    state.seq(++state_seq_);
    state.parent(dds::to_wire(tick.state));
    state.day_end(ends_day && &tick == &steps.ticks.back());
    if (auto written = states_->write(state); !written) return written;

    msg::GraphDelta delta;
    delta.household(household_);
    delta.session(session_);
    delta.split(split);
    delta.day(day_index_);
    delta.tick(tick_);
    delta.time_min(tick.time_min);
    delta.seq(state_seq_);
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
    await_consumer(seq_ + 1, config_.sample_window, buffer_next_seq_, "streak-buffer");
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
  await_consumer(seq_ + 1, config_.sample_window, buffer_next_seq_, "streak-buffer");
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
