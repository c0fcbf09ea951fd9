// SPDX-License-Identifier: Apache-2.0
// Dataset streaming and what both modes publish (see ingest_service.hpp; live mode's input in
// ingest_live.cpp).
#include "ingest_service.hpp"

#include <chrono>
#include <thread>
#include <variant>

#include <spdlog/spdlog.h>

#include "live_publisher.hpp"
#include "streak/core/atomic_max.hpp"
#include "streak/dds/model_version.hpp"
#include "streak/dds/wire.hpp"
#include "streak/scene/event_log.hpp"
#include "streak/scene/limits.hpp"

namespace streak::services {
namespace {

double wall_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

Result<std::unique_ptr<IngestService>> IngestService::create(dds::ServiceContext& ctx,
                                                             const IngestConfig& config) {
  if (config.realtime_factor < 0.0) {
    return make_error(ErrorCode::kConfig, "--realtime {} must be >= 0", config.realtime_factor);
  }
  std::unique_ptr<IngestService> self(new IngestService(ctx, config));
  auto source = scene::DatasetSource::open(config.data_dir, config.form);
  if (!source) return source.error();
  self->source_ = std::make_unique<scene::DatasetSource>(std::move(*source));
  dds::Endpoints& io = self->endpoints_;
  io.writer(dds::topics::kObservations, self->observations_);
  io.writer(dds::topics::kSessionEvents, self->events_);
  io.status_reporter(self->status_);
  IngestService* owner = self.get();
  if (config.await_model) {
    // A dataset's stream has one session per household; the robot's sessions are not known
    // ahead, only bounded.
    const std::int64_t n_sessions =
        config.live ? std::int64_t{scene::kMaxSessions}
                    : static_cast<std::int64_t>(config.households.empty()
                                                    ? self->source_->household_names().size()
                                                    : config.households.size());
    io.reader(dds::topics::kModelSnapshots, self->snapshots_,
              [owner, n_sessions](msg::ModelSnapshot&& snapshot) {
                owner->on_snapshot(snapshot, n_sessions);
              });
  }
  io.reader(dds::topics::kGraphPosition, self->graph_positions_, [owner](msg::StreamPosition&& p) {
    std::lock_guard lock(owner->position_mutex_);
    owner->graph_position_ = GraphPosition{p.run_id(), p.next_seq(), p.session(), p.household()};
  });
  if (!io.status()) return io.status().error();
  if (config.live) {
    if (Status opened = self->open_live(); !opened) return opened.error();
  }
  return self;
}

IngestService::IngestService(dds::ServiceContext& ctx, const IngestConfig& config)
    : endpoints_(ctx, "ingest"), config_(config) {}

void IngestService::on_snapshot(const msg::ModelSnapshot& snapshot, std::int64_t n_sessions) {
  // A huge version would count every later session's model as out.
  std::string reason;
  if (!dds::is_version_of(snapshot.version(), snapshot.session())) {
    reason = dds::kModelVersionRule;
  } else if (snapshot.session() < 0 || snapshot.session() >= n_sessions) {
    reason = fmt::format("the stream has {} sessions", n_sessions);
  }
  if (!reason.empty()) {
    status_->reject(dds::topics::kModelSnapshots.name,
                    fmt::format("model v{} (session {})", snapshot.version(), snapshot.session()),
                    reason + "; not taken as out");
    return;
  }
  raise_to(newest_model_, snapshot.version());
}

Status IngestService::run(const std::atomic<bool>& stop) {
  status_->heartbeat(msg::STATE_RUNNING, "starting", true);
  Status result = config_.live ? run_live(stop) : run_dataset(stop);
  // Everything written must reach the readers before the process may exit.
  endpoints_.drain();
  spdlog::info(
      "ingest: {} observations and events published, {} rejected, {} left out (the graph had "
      "them){}",
      n_published(), n_rejected(), n_skipped_,
      config_.live ? fmt::format(", {} robot inputs received again and left out", n_redelivered_)
                   : std::string());
  status_->heartbeat(msg::STATE_STOPPING, "done", true);
  return result;
}

Status IngestService::wait_for_readers(const std::atomic<bool>& stop) {
  if (auto ready = dds::await_readers(*observations_, config_.readers, stop, *status_,
                                      "is streak-graph up?");
      !ready) {
    return ready;
  }
  return dds::await_readers(*events_, config_.readers, stop, *status_, "is streak-graph up?");
}

std::optional<IngestService::GraphPosition> IngestService::graph_position() const {
  std::lock_guard lock(position_mutex_);
  return graph_position_;
}

Result<IngestService::GraphPosition> IngestService::await_graph_position(
    const std::atomic<bool>& stop) {
  const auto deadline =
      std::chrono::steady_clock::now() +
      std::chrono::milliseconds(static_cast<std::int64_t>(config_.readers.timeout_s * 1000));
  while (!stop) {
    if (auto position = graph_position()) return *position;
    if (std::chrono::steady_clock::now() > deadline) {
      return make_error(ErrorCode::kDds, "no {} after {} s (is streak-graph up?)",
                        dds::topics::kGraphPosition.name, config_.readers.timeout_s);
    }
    status_->heartbeat(msg::STATE_IDLE, "waiting for streak-graph's position");
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return GraphPosition{};
}

bool IngestService::graph_restarted() const {
  const auto position = graph_position();
  return position && position->run_id != followed_run_;
}

void IngestService::follow(const GraphPosition& position) {
  if (followed_run_ != 0) {
    spdlog::warn("ingest: streak-graph restarted; streaming again from seq {}", position.next_seq);
  } else if (position.next_seq > 1) {
    spdlog::info("ingest: streak-graph has every seq below {}; resuming there", position.next_seq);
  }
  followed_run_ = position.run_id;
  skip_below_ = position.next_seq;
  seq_ = seq_base_;
  session_ = -1;
  household_.clear();
  train_ended_ = false;
  validator_.reset();
}

Status IngestService::run_dataset(const std::atomic<bool>& stop) {
  if (auto ready = wait_for_readers(stop); !ready) return ready;
  while (!stop) {
    auto position = await_graph_position(stop);
    if (!position) return position.error();
    if (stop) break;
    follow(*position);
    if (auto streamed = stream_dataset(stop); !streamed) return streamed;
    if (stop || graph_restarted()) continue;
    if (auto persisted = await_graph_persisted(stop); !persisted) return persisted;
    if (!graph_restarted()) break;
  }
  return ok_status();
}

Status IngestService::await_graph_persisted(const std::atomic<bool>& stop) {
  // The graph service may leave first (--exit-after-sessions) or die for good: then give up,
  // after long enough for a supervisor to have restarted it.
  constexpr auto kGraphGone = std::chrono::seconds(30);
  auto last_seen = std::chrono::steady_clock::now();
  while (!stop && !graph_restarted()) {
    if (const auto position = graph_position(); position && position->next_seq > seq_) {
      return ok_status();
    }
    if (observations_->matched() > 0) last_seen = std::chrono::steady_clock::now();
    if (std::chrono::steady_clock::now() - last_seen > kGraphGone) {
      spdlog::warn("ingest: streak-graph left without persisting up to seq {}", seq_);
      return ok_status();
    }
    status_->heartbeat(msg::STATE_IDLE,
                       fmt::format("waiting for streak-graph to persist up to seq {}", seq_));
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return ok_status();
}

Status IngestService::stream_dataset(const std::atomic<bool>& stop) {
  std::vector<std::string> names = config_.households;
  if (names.empty()) names = source_->household_names();
  for (const std::string& name : names) {
    if (stop || graph_restarted()) break;
    auto nodes = source_->household_nodes(name);
    if (!nodes) {
      if (sends_next()) status_->reject(config_.data_dir, name, nodes.error().message);
      continue;
    }
    auto logs = source_->day_logs(name, *nodes, scene::BadRows::kSkip);
    if (!logs) {
      if (sends_next()) status_->reject(config_.data_dir, name, logs.error().message);
      continue;
    }
    std::uint32_t n_train = 0;
    std::uint32_t n_test = 0;
    for (const auto& log : *logs) {
      if (log.unreadable.empty()) (log.split == scene::Split::kTrain ? n_train : n_test)++;
    }
    if (!config_.include_test) n_test = 0;
    nodes_ = std::move(*nodes);
    if (auto begun = begin_session(name, n_train, n_test); !begun) return begun;
    for (const scene::DayLog& log : *logs) {
      if (stop || graph_restarted()) break;
      if (!log.unreadable.empty()) {
        if (sends_next())
          status_->reject(config_.data_dir, log.source, "day skipped: " + log.unreadable);
        continue;
      }
      if (log.split == scene::Split::kTest) {
        if (!config_.include_test) continue;
        if (!train_ended_) {
          if (auto ended = end_training(); !ended) return ended;
          if (config_.await_model && sends_next()) {
            if (auto ready = wait_for_model(
                    static_cast<std::uint32_t>(dds::model_version_for(session_)), stop);
                !ready) {
              return ready;
            }
            if (stop || graph_restarted()) return ok_status();
          }
        }
      }
      if (auto begun = begin_day(log.split, log.index, log.first_time_min); !begun) return begun;
      for (const std::string& skipped : log.skipped_rows) {  // "FILE:LINE: reason"
        if (sends_next()) status_->reject(config_.data_dir, log.source, "row skipped: " + skipped);
      }
      for (std::size_t row = 0; row < log.observations.size() && !stop; ++row) {
        if (graph_restarted()) return ok_status();
        if (sends_next()) pace(log.observations[row].time_min, stop);
        if (auto offered = offer(log.observations[row], log.where(row)); !offered) return offered;
      }
      // Stopped, the stream ends where it is, with no day or session end it has not reached: a
      // restart resumes at the graph's position.
      if (stop) return ok_status();
      if (auto ended = end_day(log.last_time_min); !ended) return ended;
      status_->heartbeat(msg::STATE_BUSY, fmt::format("{} {} day {}", name,
                                                      scene::split_name(log.split), log.index));
    }
    if (stop || graph_restarted()) return ok_status();
    if (auto ended = end_session(); !ended) return ended;
  }
  return ok_status();
}

Status IngestService::publish_event(msg::SessionEvent& event) {
  event.household(household_);
  event.session(session_);
  event.seq(++seq_);
  if (event.seq() < skip_below_) {
    ++n_skipped_;
    return ok_status();
  }
  if (auto written = events_->write(event); !written) return written;
  status_->count_published();
  return ok_status();
}

Status IngestService::begin_session(const std::string& household, std::uint32_t n_train,
                                    std::uint32_t n_test) {
  household_ = household;
  ++session_;
  train_ended_ = false;
  n_train_days_ = n_train;
  n_test_days_ = n_test;
  spdlog::info("ingest: session {} = {} ({} train, {} test days)", session_, household, n_train,
               n_test);
  msg::SessionEvent event;
  event.kind(msg::SESSION_BEGIN);
  event.n_train_days(n_train);
  event.n_test_days(n_test);
  event.last_seq(seq_ + 1);
  return publish_event(event);
}

Status IngestService::end_training() {
  train_ended_ = true;
  msg::SessionEvent event;
  event.kind(msg::TRAIN_END);
  event.n_train_days(n_train_days_);
  event.last_seq(seq_ + 1);
  return publish_event(event);
}

Status IngestService::wait_for_model(std::uint32_t version, const std::atomic<bool>& stop) {
  spdlog::info("ingest: {} training days out; waiting for model version {}", household_, version);
  const auto deadline =
      std::chrono::steady_clock::now() +
      std::chrono::milliseconds(static_cast<std::int64_t>(config_.await_timeout_s * 1000));
  while (newest_model_ < version) {
    // A restarted graph service needs the stream again before any model can come.
    if (stop || graph_restarted()) return ok_status();
    if (std::chrono::steady_clock::now() > deadline) {
      return make_error(ErrorCode::kState, "no model version {} after {} s (is streak-train up?)",
                        version, config_.await_timeout_s);
    }
    status_->heartbeat(msg::STATE_IDLE, fmt::format("waiting for model {}", version));
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  spdlog::info("ingest: model version {} is out; streaming {}'s test days", version, household_);
  return ok_status();
}

Status IngestService::end_session() {
  if (!train_ended_) {
    if (auto ended = end_training(); !ended) return ended;
  }
  msg::SessionEvent event;
  event.kind(msg::SESSION_END);
  event.n_train_days(n_train_days_);
  event.n_test_days(n_test_days_);
  event.last_seq(seq_ + 1);
  return publish_event(event);
}

Status IngestService::begin_day(scene::Split split, std::int32_t day, double first_time_min) {
  split_ = split;
  day_ = day;
  if (!config_.live) {  // live rows were validated by LiveDays
    validator_ =
        std::make_unique<scene::DayAssembler>(source_->vocabulary(), nodes_, first_time_min);
  }
  last_row_time_ = first_time_min;
  day_rows_ = 0;
  msg::SessionEvent event;
  event.kind(msg::DAY_BEGIN);
  event.split(dds::split_octet(split));
  event.day(day);
  event.first_time_min(first_time_min);
  event.last_seq(seq_ + 1);
  if (auto published = publish_event(event); !published) return published;
  day_first_seq_ = seq_;
  return ok_status();
}

Status IngestService::offer(const scene::Observation& row, const std::string& source) {
  // The validator is the graph service's assembler run ahead: a row it refuses would break the
  // day there too, so it is stopped here, where its origin is known.
  if (auto checked = validator_->add(row); !checked) {
    if (sends_next()) status_->reject(config_.data_dir, source, checked.error().message);
    return ok_status();
  }
  return publish_row(row);
}

Status IngestService::publish_row(const scene::Observation& row) {
  msg::Observation message;
  message.household(household_);
  message.seq(++seq_);
  message.split(dds::to_msg(split_));
  message.day(day_);
  message.time_min(row.time_min);
  message.object_id(row.object_id);
  message.relation(dds::to_msg(row.relation));
  message.location_id(row.location_id);
  if (message.seq() < skip_below_) {
    ++n_skipped_;
  } else {
    if (auto written = observations_->write(message); !written) return written;
    status_->count_published();
  }
  last_row_time_ = row.time_min;
  ++day_rows_;
  return ok_status();
}

Status IngestService::advance_day(double time_min) {
  msg::SessionEvent event;
  event.kind(msg::TIME_ADVANCE);
  event.split(dds::split_octet(split_));
  event.day(day_);
  event.last_time_min(time_min);
  event.last_seq(seq_);
  return publish_event(event);
}

Status IngestService::end_day(double last_time_min) {
  if (validator_) {
    if (auto closed = validator_->finish(last_time_min); !closed && sends_next()) {
      status_->reject(config_.data_dir, fmt::format("{} day {} end", household_, day_),
                      closed.error().message);
    }
    validator_.reset();
  }
  msg::SessionEvent event;
  event.kind(msg::DAY_END);
  event.split(dds::split_octet(split_));
  event.day(day_);
  event.last_time_min(last_time_min);
  event.last_seq(seq_);
  event.n_items(day_rows_);
  return publish_event(event);
}

void IngestService::pace(double time_min, const std::atomic<bool>& stop) {
  if (config_.realtime_factor <= 0.0) return;
  // The gap to the previous row in simulated minutes, played at F x real time.
  const double until =
      wall_seconds() + (time_min - last_row_time_) * 60.0 / config_.realtime_factor;
  while (!stop && wall_seconds() < until) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

}  // namespace streak::services
