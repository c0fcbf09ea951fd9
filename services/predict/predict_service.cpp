// SPDX-License-Identifier: Apache-2.0
// Model snapshots, graph states and requests -> relocation predictions (see predict_service.hpp).
#include "predict_service.hpp"

#include <cmath>

#include <spdlog/spdlog.h>

#include "streak/core/state_file.hpp"
#include "streak/dds/wire.hpp"
#include "streak/learn/model_mask.hpp"
#include "streak/model/kernel_isa.hpp"
#include "streak/scene/dataset.hpp"

namespace streak::services {
namespace {

// Trained GTM parameters stay within a few units; a snapshot with any beyond this is not a model
// the trainer made (the forgeries seen were +-1e30), and would overflow float activations.
constexpr float kMaxAbsParameter = 1e3f;

// "07:30" for minutes since midnight (hours past 24 stay as they are: the day's own clock).
std::string clock_of(double time_min) {
  const auto minutes = static_cast<long>(std::floor(time_min));
  return fmt::format("{:02d}:{:02d}", minutes / 60, minutes % 60);
}

}  // namespace

Result<std::unique_ptr<PredictService>> PredictService::create(dds::ServiceContext& ctx,
                                                               const PredictConfig& config) {
  const RolloutOptions options{config.n_steps, config.dt_min, config.rule};
  if (auto valid = validate_rollout_options(options); !valid) return valid.error();
  auto source = scene::DatasetSource::open(config.data_dir);
  if (!source) return source.error();
  std::unique_ptr<PredictService> self(new PredictService(ctx, config, source->vocabulary()));
  if (auto loaded = self->load_state(); !loaded) return loaded.error();
  if (auto loaded = self->load_scores(); !loaded) return loaded.error();

  auto predictions =
      dds::Writer<msg::RelocationPredictionPubSubType>::create(ctx, dds::topics::kPredictions);
  if (!predictions) return predictions.error();
  self->predictions_ = std::move(*predictions);
  auto position =
      dds::Writer<msg::StreamPositionPubSubType>::create(ctx, dds::topics::kPredictPosition);
  if (!position) return position.error();
  self->position_ = std::move(*position);
  auto day_scores = dds::Writer<msg::DayScorePubSubType>::create(ctx, dds::topics::kDayScores);
  if (!day_scores) return day_scores.error();
  self->day_scores_ = std::move(*day_scores);
  auto status = dds::StatusReporter::create(ctx, "predict");
  if (!status) return status.error();
  self->status_ = std::move(*status);

  PredictService* owner = self.get();
  auto snapshots = dds::Reader<msg::ModelSnapshotPubSubType>::create(
      ctx, dds::topics::kModelSnapshots,
      [owner](msg::ModelSnapshot&& snapshot) { owner->on_snapshot(std::move(snapshot)); });
  if (!snapshots) return snapshots.error();
  self->snapshots_ = std::move(*snapshots);
  auto states = dds::Reader<msg::GraphStatePubSubType>::create(
      ctx, dds::topics::kGraphStates,
      [owner](msg::GraphState&& state) { owner->inbox_.push(std::move(state)); });
  if (!states) return states.error();
  self->states_ = std::move(*states);
  auto requests = dds::Reader<msg::PredictionRequestPubSubType>::create(
      ctx, dds::topics::kPredictionRequests,
      [owner](msg::PredictionRequest&& request) { owner->inbox_.push(std::move(request)); });
  if (!requests) return requests.error();
  self->requests_ = std::move(*requests);
  spdlog::info(
      "predict: {} nodes ({} evaluated), {} steps of {} min, move ratio {}, threshold {}; GTM "
      "kernels {}",
      self->vocabulary_.size(), self->mask_.n_evaluated(), config.n_steps, config.dt_min,
      config.rule.move_ratio, config.rule.threshold, model::kernel_isa());
  return self;
}

PredictService::PredictService(dds::ServiceContext& ctx, const PredictConfig& config,
                               scene::Vocabulary vocabulary)
    : ctx_(ctx),
      config_(config),
      vocabulary_(std::move(vocabulary)),
      mask_(learn::model_mask(vocabulary_)),
      n_params_(model::ParamLayout(vocabulary_.size()).n_params()),
      scorer_(mask_.evaluated_rows(), vocabulary_.size(), config.n_steps) {}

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

Status PredictService::load_scores() {
  if (config_.scores_path.empty()) return ok_status();
  auto store = store::ScoreStore::open(config_.scores_path, vocabulary_.size());
  if (!store) return store.error();
  score_store_ = std::move(*store);
  auto next_seq = score_store_->next_seq();
  if (!next_seq) return next_seq.error();
  scored_next_seq_ = *next_seq;
  auto open = score_store_->open_day();
  if (!open) return open.error();
  const std::size_t n_pending = open->pending.size();
  if (auto restored = scorer_.restore(std::move(*open)); !restored) {
    return make_error(ErrorCode::kStorage, "{}: the open day: {}", config_.scores_path,
                      restored.error().message);
  }
  if (n_pending > 0) {
    spdlog::info("predict: scores in {}: states scored up to seq {}, {} predictions pending",
                 config_.scores_path, scored_next_seq_ - 1, n_pending);
  }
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

std::uint32_t PredictService::newest_model_in_reach() const {
  if (newest_state_session_ < 0) return kNewestModel;
  // The model of session k comes after k's training-day states: v(k + 1) at most; and the
  // version after the one in use, as the trainer publishes them.
  const std::int64_t by_states = newest_state_session_ + 1;
  const std::int64_t next = std::int64_t{model_version_.load()} + 1;
  return static_cast<std::uint32_t>(
      std::min<std::int64_t>(std::max(by_states, next), std::numeric_limits<std::uint32_t>::max()));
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
  return publish_position();
}

Status PredictService::publish_position() {
  msg::StreamPosition position;
  position.consumer("predict");
  position.run_id(0);
  position.next_seq(answered_seq_ + 1);
  position.session(-1);
  return position_->write(position);
}

PredictCounts PredictService::counts() const {
  std::lock_guard lock(counts_mutex_);
  return counts_;
}

// Listener thread: queue the snapshot and wake the service thread. Without await_model only the
// newest waits; with it every version does, for the states of its session still to come.
void PredictService::on_snapshot(msg::ModelSnapshot&& snapshot) {
  {
    std::lock_guard lock(pending_mutex_);
    const std::uint32_t version = snapshot.version();
    pending_models_.insert_or_assign(version, std::move(snapshot));
    // Adoption takes the newest a state allows and drops the older ones; far-future versions
    // (a forged one waits here for good) are what a flood would add.
    while (pending_models_.size() > kMaxPendingModels) {
      const auto newest = std::prev(pending_models_.end());
      status_->reject(
          dds::topics::kModelSnapshots.name, fmt::format("model v{}", newest->first),
          fmt::format("more than {} models wait for their session's states", kMaxPendingModels));
      pending_models_.erase(newest);
    }
  }
  inbox_.push(ModelArrived{});
}

Status PredictService::run(const std::atomic<bool>& stop) {
  if (auto ready = dds::await_readers(*predictions_, config_.prediction_readers, stop, *status_,
                                      "is the subscriber up?");
      !ready) {
    return ready;
  }
  if (auto published = publish_position(); !published) return published;
  status_->heartbeat(msg::STATE_RUNNING, "waiting for graph states", true);
  while (!stop) {
    auto item = inbox_.pop(std::chrono::milliseconds(100));
    // Without await_model the newest model serves every prediction from here on; with it the
    // states choose (release_held_states).
    if (!config_.await_model) adopt_pending_model(newest_model_in_reach());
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
                 held_.front().session() + 1);
  }
  predictions_->wait_for_acknowledgments(std::chrono::seconds(10));
  day_scores_->wait_for_acknowledgments(std::chrono::seconds(10));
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
  const std::int64_t version = std::int64_t{state.session()} + (is_test_day(state) ? 1 : 0);
  return static_cast<std::uint32_t>(std::max<std::int64_t>(version, 0));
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
  std::optional<msg::ModelSnapshot> snapshot;
  {
    std::lock_guard lock(pending_mutex_);
    const auto end = pending_models_.upper_bound(max_version);
    if (end == pending_models_.begin()) return;
    snapshot = std::move(std::prev(end)->second);
    pending_models_.erase(pending_models_.begin(), end);  // the older ones are superseded
  }
  status_->count_received();
  const std::string source = fmt::format("model v{} (session {}, {})", snapshot->version(),
                                         snapshot->session(), snapshot->strategy());
  const auto& parameters = snapshot->parameters();
  std::string reason;
  if (snapshot->version() == 0) {
    reason = "version 0 is reserved for 'no model yet'";
  } else if (std::int64_t{snapshot->version()} != std::int64_t{snapshot->session()} + 1) {
    reason = "a model's version is its session + 1";
  } else if (snapshot->version() <= model_version_) {
    // The trainer's versions only grow (sessions completed); an equal or older one is a replay
    // or a forgery, never a model to go back to.
    reason = fmt::format("version is not newer than v{} in use", model_version_.load());
  } else if (snapshot->n_nodes() != static_cast<std::uint32_t>(vocabulary_.size())) {
    reason = fmt::format("n_nodes {} but the vocabulary has {}", snapshot->n_nodes(),
                         vocabulary_.size());
  } else if (snapshot->hidden() != static_cast<std::uint32_t>(model::kHidden)) {
    reason = fmt::format("hidden width {}, expected {}", snapshot->hidden(), model::kHidden);
  } else if (static_cast<Eigen::Index>(parameters.size()) != n_params_) {
    reason = fmt::format("{} parameters, expected {} for N = {}", parameters.size(), n_params_,
                         vocabulary_.size());
  } else {
    for (std::size_t i = 0; i < parameters.size() && reason.empty(); ++i) {
      if (!std::isfinite(parameters[i])) {
        reason = fmt::format("parameter {} is not finite", i);
      } else if (std::abs(parameters[i]) > kMaxAbsParameter) {
        reason = fmt::format("parameter {} = {:g} is outside +-{:g}", i, parameters[i],
                             kMaxAbsParameter);
      }
    }
  }
  if (!reason.empty()) {
    status_->reject(dds::topics::kModelSnapshots.name, source, reason);
    return;
  }
  const Eigen::Map<const Eigen::VectorXf> params(parameters.data(), n_params_);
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
  if (state.seq() < scored_next_seq_) return ok_status();  // scored before a restart
  eval::ScoredTick tick;
  tick.day = {state.household(), state.session(),
              is_test_day(state) ? scene::Split::kTest : scene::Split::kTrain, state.day()};
  tick.tick = state.tick();
  tick.time_min = state.time_min();
  tick.day_end = state.day_end();
  tick.state = std::move(parent);
  tick.moves = std::move(moves);
  tick.model_version = model_version;
  const std::uint64_t n_dropped = scorer_.n_dropped();
  const std::vector<eval::DayScore> closed = scorer_.add(std::move(tick));
  if (scorer_.n_dropped() > n_dropped) {
    spdlog::warn(
        "predict: {} day {} tick {}: {} predictions before it not scored (a tick "
        "between was rejected or lost)",
        state.household(), state.day(), state.tick(), scorer_.n_dropped() - n_dropped);
  }
  for (const eval::DayScore& day : closed) {
    if (auto published = publish_day_score(day); !published) return published;
  }
  scored_next_seq_ = state.seq() + 1;
  if (!score_store_) return ok_status();
  return score_store_->commit(closed, scorer_.open_day(), scored_next_seq_);
}

Status PredictService::publish_day_score(const eval::DayScore& score) {
  msg::DayScore message;
  message.household(score.day.household);
  message.session(score.day.session);
  message.split(dds::split_octet(score.day.split));
  message.day(score.day.day);
  message.model_version(score.model_version);
  message.n_ticks(static_cast<std::uint32_t>(score.n_ticks));
  for (const eval::OutcomeCounts& c : score.by_lookahead) {
    msg::OutcomeCounts counts;
    counts.n_moved_correct(static_cast<std::uint64_t>(c.n_moved_correct));
    counts.n_moved_wrong(static_cast<std::uint64_t>(c.n_moved_wrong));
    counts.n_moved_missed(static_cast<std::uint64_t>(c.n_moved_missed));
    counts.n_unmoved_wrong(static_cast<std::uint64_t>(c.n_unmoved_wrong));
    counts.n_unmoved_correct(static_cast<std::uint64_t>(c.n_unmoved_correct));
    message.by_lookahead().push_back(counts);
  }
  if (auto written = day_scores_->write(message); !written) return written;
  status_->count_published();
  {
    std::lock_guard lock(counts_mutex_);
    ++counts_.n_day_scores;
  }
  const eval::OutcomeCounts& first = score.by_lookahead.front();
  spdlog::info(
      "predict: score {} {} day {} model v{}: {} ticks, Moved Correct {:.1f} % at {:g} min ({} of "
      "{} moves), Unmoved Correct {:.1f} %",
      score.day.household, score.day.split == scene::Split::kTest ? "test" : "train", score.day.day,
      score.model_version, score.n_ticks, first.moved_correct_percent(), config_.dt_min,
      first.n_moved_correct, first.n_moved(), first.unmoved_correct_percent());
  return ok_status();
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
  const std::string when = clock_of(prediction.time_min());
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
