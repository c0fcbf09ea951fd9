// SPDX-License-Identifier: Apache-2.0
// Model snapshots, graph states and requests -> relocation predictions (see predict_service.hpp).
#include "predict_service.hpp"

#include <cmath>

#include <spdlog/spdlog.h>

#include "streak/core/state_file.hpp"
#include "streak/dds/model_version.hpp"
#include "streak/dds/wire.hpp"
#include "streak/learn/model_mask.hpp"
#include "streak/model/kernel_isa.hpp"
#include "streak/scene/dataset.hpp"
#include "streak/scene/live_clock.hpp"

namespace streak::services {

Result<std::unique_ptr<PredictService>> PredictService::create(dds::ServiceContext& ctx,
                                                               const PredictConfig& config) {
  const RolloutOptions options{config.n_steps, config.dt_min, config.rule};
  if (auto valid = validate_rollout_options(options); !valid) return valid.error();
  auto source = scene::DatasetSource::open(config.data_dir);
  if (!source) return source.error();
  std::unique_ptr<PredictService> self(new PredictService(ctx, config, source->vocabulary()));
  if (auto loaded = self->load_state(); !loaded) return loaded.error();
  if (auto opened = self->scoring_.open(config.scores_path, self->vocabulary_.size()); !opened) {
    return opened.error();
  }

  dds::Endpoints& io = self->endpoints_;
  io.writer(dds::topics::kPredictions, self->predictions_);
  io.position_publisher(dds::topics::kPredictPosition, 0, self->position_);
  io.writer(dds::topics::kDayScores, self->day_scores_);
  io.status_reporter(self->status_);
  io.reader(dds::topics::kModelSnapshots, self->snapshots_,
            [owner = self.get()](msg::ModelSnapshot&& snapshot) {
              owner->on_snapshot(std::move(snapshot));
            });
  io.reader(dds::topics::kGraphStates, self->states_, self->inbox_);
  io.reader(dds::topics::kPredictionRequests, self->requests_, self->inbox_);
  if (!io.status()) return io.status().error();
  self->scoring_.connect(*self->day_scores_, *self->status_);
  spdlog::info(
      "predict: {} nodes ({} evaluated), {} steps of {} min, move ratio {}, threshold {}; GTM "
      "kernels {}",
      self->vocabulary_.size(), self->mask_.n_evaluated(), config.n_steps, config.dt_min,
      config.rule.move_ratio, config.rule.threshold, model::kernel_isa());
  return self;
}

PredictService::PredictService(dds::ServiceContext& ctx, const PredictConfig& config,
                               scene::Vocabulary vocabulary)
    : endpoints_(ctx, "predict"),
      config_(config),
      vocabulary_(std::move(vocabulary)),
      mask_(learn::model_mask(vocabulary_)),
      gate_(static_cast<std::uint32_t>(vocabulary_.size()), model::kHidden,
            static_cast<std::size_t>(model::ParamLayout(vocabulary_.size()).n_params())),
      scoring_(mask_.evaluated_rows(), vocabulary_.size(), config.n_steps, config.dt_min) {}

namespace {
constexpr const char* kStateFormat = "streak-predict-state";
constexpr int kStateVersion = 1;
}  // namespace

Status PredictService::load_state() {
  if (config_.state_path.empty()) return ok_status();
  auto doc = load_state_file(config_.state_path, kStateFormat, kStateVersion);
  if (!doc) return doc.error();
  if (!*doc) return ok_status();
  try {
    answered_seq_ = (**doc).at("answered_seq").get<std::uint64_t>();
    counts_.n_missed = (**doc).at("n_missed").get<std::uint64_t>();
  } catch (const nlohmann::json::exception& e) {
    return make_error(ErrorCode::kParse, "{}: {}", config_.state_path, e.what());
  }
  admitted_seq_ = answered_seq_;
  spdlog::info("predict: states answered up to seq {}; continuing after it", answered_seq_);
  return ok_status();
}

bool PredictService::admit(const msg::GraphState& state) {
  std::uint64_t& last = admitted_seq_;
  if (state.seq() <= last) {
    std::lock_guard lock(counts_mutex_);
    ++counts_.n_repeated;
    return false;
  }
  if (state.seq() > last + 1) {
    const std::uint64_t missed = state.seq() - last - 1;
    {
      std::lock_guard lock(counts_mutex_);
      counts_.n_missed += missed;
    }
    status_->reject(dds::topics::kGraphStates.name,
                    fmt::format("state seqs {}..{} (before {}'s)", last + 1, state.seq() - 1,
                                state.household()),
                    fmt::format("{} ticks never arrived: not answered", missed));
  }
  last = state.seq();
  newest_state_session_ = std::max<std::int64_t>(newest_state_session_, state.session());
  return true;
}

Status PredictService::mark_answered(const msg::GraphState& state) {
  answered_seq_ = state.seq();
  if (!config_.state_path.empty()) {
    if (auto saved =
            save_state_file(config_.state_path, kStateFormat, kStateVersion,
                            {{"answered_seq", answered_seq_}, {"n_missed", counts().n_missed}});
        !saved) {
      return saved;
    }
  }
  return position_->publish(answered_seq_ + 1);
}

PredictCounts PredictService::counts() const {
  std::lock_guard lock(counts_mutex_);
  PredictCounts counts = counts_;
  counts.n_day_scores = scoring_.n_day_scores();
  return counts;
}

// Listener thread: the snapshot waits in the gate; the wake-up makes run() look at it.
void PredictService::on_snapshot(msg::ModelSnapshot&& snapshot) {
  gate_.offer(std::move(snapshot), *status_);
  inbox_.push(ModelArrived{});
}

Status PredictService::run(const std::atomic<bool>& stop) {
  if (auto ready = dds::await_readers(*predictions_, config_.prediction_readers, stop, *status_,
                                      "is the subscriber up?");
      !ready) {
    return ready;
  }
  if (auto published = position_->publish(answered_seq_ + 1); !published) return published;
  status_->heartbeat(msg::STATE_RUNNING, "waiting for graph states", true);
  while (!stop) {
    auto item = inbox_.pop(std::chrono::milliseconds(100));
    // Without await_model the newest model serves every prediction from here on; with it the
    // states choose (release_held_states).
    if (!config_.await_model)
      adopt_pending_model(newest_model_in_reach(newest_state_session_, model_version_));
    if (auto released = release_held_states(); !released) return released;
    if (!item) {
      status_->heartbeat(msg::STATE_IDLE, fmt::format("model v{}", model_version_.load()));
      continue;
    }
    Status handled = ok_status();
    if (auto* state = std::get_if<msg::GraphState>(&*item)) {
      status_->count_received();
      if (!admit(*state)) continue;
      if (config_.await_model) {
        hold(std::move(*state));
        handled = release_held_states();
      } else {
        handled = on_state(*state);
      }
    } else if (const auto* request = std::get_if<msg::PredictionRequest>(&*item)) {
      status_->count_received();
      handled = on_request(*request);
    }
    if (!handled) return handled;
    status_->heartbeat(msg::STATE_BUSY, fmt::format("model v{}", model_version_.load()));
  }
  if (!held_.empty()) {
    spdlog::warn("predict: stopped with {} states unanswered, waiting for model v{}", held_.size(),
                 dds::model_version_for(held_.front().session()));
  }
  endpoints_.drain();
  const PredictCounts counts = this->counts();
  spdlog::info(
      "predict: {} states and {} requests answered, {} relocations predicted, {} models "
      "adopted (newest v{}), {} rejected, {} states answered before, {} ticks missed, {} day "
      "scores",
      counts.n_states, counts.n_requests, counts.n_relocations, counts.n_models,
      model_version_.load(), status_->n_rejected(), counts.n_repeated, counts.n_missed,
      counts.n_day_scores);
  status_->heartbeat(msg::STATE_STOPPING, "done", true);
  return ok_status();
}

bool PredictService::is_test_day(const msg::GraphState& state) {
  return state.split() == dds::split_octet(scene::Split::kTest);
}

std::uint32_t PredictService::newest_model_for(const msg::GraphState& state) {
  return services::newest_model_for(state.session(), is_test_day(state));
}

bool PredictService::needs_newer_model(const msg::GraphState& state) const {
  return model_version_.load() < newest_model_for(state);
}

void PredictService::hold(msg::GraphState&& state) {
  held_.push_back(std::move(state));
  std::lock_guard lock(counts_mutex_);
  counts_.n_held = held_.size();
}

Status PredictService::release_held_states() {
  while (!held_.empty()) {
    const msg::GraphState& front = held_.front();
    // A snapshot can arrive before states of an earlier session (across hosts, or while states
    // queue up here): it is adopted only when the states reach its session.
    adopt_pending_model(newest_model_for(front));
    if (needs_newer_model(front)) break;
    // Out of the count before it is answered: whoever sees its prediction sees it released.
    const msg::GraphState released = std::move(held_.front());
    held_.pop_front();
    front_blocked_since_.reset();
    {
      std::lock_guard lock(counts_mutex_);
      counts_.n_held = held_.size();
    }
    if (auto handled = on_state(released); !handled) return handled;
  }
  if (held_.empty()) return ok_status();
  const auto now = std::chrono::steady_clock::now();
  if (!front_blocked_since_) {
    const msg::GraphState& front = held_.front();
    spdlog::info("predict: holding {} session {}'s {} days until model v{} (in use: v{})",
                 front.household(), front.session(), is_test_day(front) ? "test" : "training",
                 newest_model_for(front), model_version_.load());
    front_blocked_since_ = now;
  }
  if (std::chrono::duration<double>(now - *front_blocked_since_).count() >
      config_.await_timeout_s) {
    const msg::GraphState& front = held_.front();
    return make_error(ErrorCode::kState,
                      "no model v{} after {} s for {} session {}'s states ({} states held, "
                      "model v{} in use; is streak-train up?)",
                      newest_model_for(front), config_.await_timeout_s, front.household(),
                      front.session(), held_.size(), model_version_.load());
  }
  return ok_status();
}

void PredictService::adopt_pending_model(std::uint32_t max_version) {
  std::optional<msg::ModelSnapshot> snapshot = gate_.take(max_version);
  if (!snapshot) return;
  status_->count_received();
  const std::string source = fmt::format("model v{} (session {}, {})", snapshot->version(),
                                         snapshot->session(), snapshot->strategy());
  if (auto problem = gate_.problem(*snapshot, model_version_)) {
    status_->reject(dds::topics::kModelSnapshots.name, source, *problem);
    return;
  }
  const auto& parameters = snapshot->parameters();
  const Eigen::Map<const Eigen::VectorXf> params(parameters.data(),
                                                 static_cast<Eigen::Index>(parameters.size()));
  model_ = std::make_unique<model::Gtm<float>>(mask_, params);
  model_version_ = snapshot->version();
  {
    std::lock_guard lock(counts_mutex_);
    ++counts_.n_models;
  }
  spdlog::info("predict: using {}", source);
}

std::optional<std::string> PredictService::check_state(const std::vector<std::int16_t>& parent,
                                                       scene::ParentVector& out) const {
  auto state = dds::from_wire(parent, static_cast<std::size_t>(vocabulary_.size()));
  if (!state) return state.error().message;
  for (const scene::NodeIndex i : vocabulary_.evaluated_nodes()) {
    if ((*state)[static_cast<std::size_t>(i)] == scene::kNoParent) {
      return fmt::format("movable node {} ({}) has no parent", i, vocabulary_.node(i).class_name);
    }
  }
  out = std::move(*state);
  return std::nullopt;
}

Status PredictService::on_state(const msg::GraphState& state) {
  scene::ParentVector parent;
  if (auto reason = check_state(state.parent(), parent)) {
    status_->reject(dds::topics::kGraphStates.name,
                    fmt::format("{} day {} tick {} seq {}", state.household(), state.day(),
                                state.tick(), state.seq()),
                    *reason);
    return mark_answered(state);
  }
  msg::RelocationPrediction prediction;
  prediction.household(state.household());
  prediction.request_id(0);
  prediction.split(state.split());
  prediction.day(state.day());
  prediction.tick(state.tick());
  prediction.time_min(state.time_min());
  auto moves = predict(parent, config_.n_steps, prediction);
  if (!moves) return moves.error();
  if (auto scored = score(state, std::move(parent), std::move(*moves), prediction.model_version());
      !scored) {
    return scored;
  }
  return mark_answered(state);
}

Status PredictService::score(const msg::GraphState& state, scene::ParentVector parent,
                             std::vector<PredictedMove> moves, std::uint32_t model_version) {
  eval::ScoredTick tick;
  tick.day = {state.household(), state.session(),
              is_test_day(state) ? scene::Split::kTest : scene::Split::kTrain, state.day()};
  tick.tick = state.tick();
  tick.time_min = state.time_min();
  tick.day_end = state.day_end();
  tick.state = std::move(parent);
  tick.moves = std::move(moves);
  tick.model_version = model_version;
  return scoring_.score(state.seq(), std::move(tick));
}

Status PredictService::on_request(const msg::PredictionRequest& request) {
  const std::string source =
      fmt::format("{} request {}", request.household(), request.request_id());
  std::optional<std::string> reason;
  scene::ParentVector parent;
  if (request.request_id() == 0) {
    reason = "request_id 0 is reserved for graph-state predictions";
  } else if (request.n_steps() < 1 ||
             request.n_steps() > static_cast<std::uint32_t>(scene::kMaxLookahead)) {
    reason = fmt::format("n_steps {} outside 1..{}", request.n_steps(), scene::kMaxLookahead);
  } else {
    reason = check_state(request.parent(), parent);
  }
  if (reason) {
    status_->reject(dds::topics::kPredictionRequests.name, source, *reason);
    return ok_status();
  }
  msg::RelocationPrediction prediction;
  prediction.household(request.household());
  prediction.request_id(request.request_id());
  prediction.time_min(request.time_min());
  const auto n_steps = static_cast<std::int32_t>(request.n_steps());
  auto predicted = predict(parent, n_steps, prediction);
  if (!predicted) return predicted.error();
  return ok_status();
}

Result<std::vector<PredictedMove>> PredictService::predict(const scene::ParentVector& state,
                                                           std::int32_t n_steps,
                                                           msg::RelocationPrediction& prediction) {
  prediction.model_version(model_ ? model_version_.load() : 0U);
  std::vector<PredictedMove> moves;
  if (model_) {
    const RolloutOptions options{n_steps, config_.dt_min, config_.rule};
    moves = rollout_moves(*model_, state, prediction.time_min(), options);
    for (const PredictedMove& move : moves) {
      msg::ObjectRelocation relocation;
      relocation.node(move.node);
      relocation.object_id(vocabulary_.node(move.node).id);
      relocation.from_node(move.from);
      relocation.to_node(move.to);
      relocation.probability(move.probability);
      relocation.step(static_cast<std::uint32_t>(move.step));
      relocation.minutes_ahead(static_cast<float>((move.step + 1) * config_.dt_min));
      prediction.relocations().push_back(relocation);
    }
  }
  if (auto written = predictions_->write(prediction); !written) return written.error();
  status_->count_published();
  {
    std::lock_guard lock(counts_mutex_);
    ++(prediction.request_id() == 0 ? counts_.n_states : counts_.n_requests);
    counts_.n_relocations += prediction.relocations().size();
  }
  ++n_predictions_;  // after the counts, so a test that sees it also sees them
  if (spdlog::should_log(spdlog::level::debug)) log_prediction(prediction);
  return moves;
}

// One line per relocation: "household0 07:30 mug: table -> sink in 20 min (p=0.61)".
void PredictService::log_prediction(const msg::RelocationPrediction& prediction) const {
  const std::string when = scene::clock_time_text(prediction.time_min());
  if (prediction.relocations().empty()) {
    spdlog::debug("{} {}: no relocation predicted (model v{})", prediction.household(), when,
                  prediction.model_version());
    return;
  }
  for (const msg::ObjectRelocation& r : prediction.relocations()) {
    spdlog::debug("{} {} {}: {} -> {} in {} min (p={:.2f})", prediction.household(), when,
                  vocabulary_.node(r.node()).class_name, vocabulary_.node(r.from_node()).class_name,
                  vocabulary_.node(r.to_node()).class_name, r.minutes_ahead(), r.probability());
  }
}

}  // namespace streak::services
