// SPDX-License-Identifier: Apache-2.0
// Graph state -> prediction latency through the real PredictService, and its throughput. The
// bench stands in for the graph service and the robot: it publishes a model snapshot (a trainer
// checkpoint, or a seeded GTM) and the training-day states of the dataset's first household at a
// paced rate, and times each state from just before its write until its prediction arrives (both
// ends in this process: one clock, whatever lies between). Then it writes --burst states back to
// back and reports the predictions per second at full speed.
// A trained model (--checkpoint) makes the rollout take its 12 steps, as in the pipeline; a seeded
// GTM predicts every object to move within the first steps, which ends the rollout early (a
// lower bound: here about a tenth of the cost).
// The predictor runs in this process on a participant of its own (--predict in-process: Fast DDS
// hands the samples over inside the process, no transport) or anywhere else (--predict external:
// a streak-predict with the same --data, --domain and transport), so the figures include shared
// memory or UDP. bench/latency.sh runs both on this host and, as root, across two network
// namespaces (deploy/netns-hosts.sh --latency).
//   build/bench/latency/bench_latency --data DIR [--checkpoint FILE] [--rate 20] [--states 1000]
#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <thread>
#include <vector>

#include "predict_service.hpp"
#include "streak/dds/service_main.hpp"
#include "streak/dds/wire.hpp"
#include "streak/learn/model_mask.hpp"
#include "streak/model/checkpoint.hpp"
#include "streak/scene/dataset.hpp"

namespace streak::bench {
namespace {

using Clock = std::chrono::steady_clock;

// States written one at a time until the snapshot is in use (it may match after the states do)
// and then this many more, so caches and connections are warm when the timing starts.
constexpr int kWarmStates = 20;
constexpr int kMaxWarmupStates = 1000;

struct LatencyConfig {
  std::string data_dir;
  std::string checkpoint;   // trainer checkpoint for the snapshot; empty: a GTM seeded with 1
  bool external = false;    // a streak-predict elsewhere instead of the service in this process
  double rate_hz = 20.0;    // paced states per second
  int n_states = 1000;      // paced states timed
  int n_burst = 500;        // states written back to back for the throughput
  double timeout_s = 60.0;  // for the predictor to match, and for the next prediction
  std::string label;        // first cell of the row; empty: transport and where predict runs
  bool header = true;
};

struct Figures {
  double p50_us = 0;
  double p99_us = 0;
  double max_us = 0;
  double predictions_per_s = 0;
};

struct InputState {
  std::vector<std::int16_t> parent;  // N
  double time_min = 0;               // the tick time of the state
};

Result<std::vector<InputState>> input_states(const scene::Dataset& dataset,
                                             const std::string& data_dir) {
  if (dataset.households.empty())
    return make_error(ErrorCode::kConfig, "{}: no households", data_dir);
  std::vector<InputState> states;
  for (const scene::Day& day : dataset.households.front().train) {
    for (const scene::Sample& sample : day.samples) {
      states.push_back({dds::to_wire(sample.before), sample.time_min - scene::kDefaultDtMin});
    }
  }
  if (states.empty()) return make_error(ErrorCode::kConfig, "{}: no training samples", data_dir);
  return states;
}

Result<msg::ModelSnapshot> make_snapshot(const scene::Vocabulary& vocabulary,
                                         const std::string& checkpoint) {
  Eigen::VectorXf params;
  if (checkpoint.empty()) {
    params = model::Gtm<float>(learn::model_mask(vocabulary), 1).params();
  } else {
    auto loaded = model::load_checkpoint(checkpoint);
    if (!loaded) return loaded.error();
    const model::ParamLayout layout(static_cast<std::int32_t>(vocabulary.size()));
    if (auto fits = model::check_checkpoint_layout(*loaded, layout); !fits) return fits.error();
    params = loaded->params;
  }
  msg::ModelSnapshot snapshot;
  snapshot.version(1);
  snapshot.session(0);
  snapshot.strategy("bench");
  snapshot.n_nodes(static_cast<std::uint32_t>(vocabulary.size()));
  snapshot.hidden(model::kHidden);
  snapshot.parameters(std::vector<float>(params.data(), params.data() + params.size()));
  return snapshot;
}

// The graph's and the robot's ends. Ticks number the states written (0, 1, ...); a prediction
// names the tick of its state, which gives its arrival time to that state.
class Probe {
 public:
  static Result<std::unique_ptr<Probe>> create(dds::ServiceContext& ctx,
                                               std::vector<InputState> inputs,
                                               std::size_t n_ticks) {
    std::unique_ptr<Probe> self(new Probe(std::move(inputs), n_ticks));
    auto snapshots =
        dds::Writer<msg::ModelSnapshotPubSubType>::create(ctx, dds::topics::kModelSnapshots);
    if (!snapshots) return snapshots.error();
    self->snapshots_ = std::move(*snapshots);
    auto states = dds::Writer<msg::GraphStatePubSubType>::create(ctx, dds::topics::kGraphStates);
    if (!states) return states.error();
    self->states_ = std::move(*states);
    Probe* owner = self.get();
    auto predictions = dds::Reader<msg::RelocationPredictionPubSubType>::create(
        ctx, dds::topics::kPredictions,
        [owner](msg::RelocationPrediction&& prediction) { owner->on_prediction(prediction); });
    if (!predictions) return predictions.error();
    self->predictions_ = std::move(*predictions);
    return self;
  }

  // The predictor's readers of the snapshot and of the states matched.
  bool wait_for_predictor(std::chrono::milliseconds timeout) const {
    return snapshots_->wait_for_readers(1, timeout) && states_->wait_for_readers(1, timeout);
  }

  Status publish_model(const msg::ModelSnapshot& snapshot) { return snapshots_->write(snapshot); }

  Status write_state(std::uint32_t tick) {
    const InputState& input = inputs_[tick % inputs_.size()];
    msg::GraphState state;
    state.household("household0");
    state.session(0);
    state.split(dds::split_octet(scene::Split::kTrain));
    state.day(0);
    state.tick(tick);
    state.time_min(input.time_min);
    state.seq(std::uint64_t{tick} + 1);
    state.parent(input.parent);
    sent_[tick] = Clock::now();
    return states_->write(state);
  }

  // Until the predictions of ticks 0 .. n - 1 all arrived (the predictor answers in order);
  // false once none arrived for `timeout`, so a long burst needs no longer timeout.
  bool wait_answered(std::uint32_t n, std::chrono::milliseconds timeout) {
    std::unique_lock lock(mutex_);
    while (n_received_ < n) {
      const std::uint32_t before = n_received_;
      if (!answered_.wait_for(lock, timeout, [&] { return n_received_ != before; })) return false;
    }
    return true;
  }

  std::uint32_t model_version_of(std::uint32_t tick) {
    std::lock_guard lock(mutex_);
    return versions_[tick];
  }
  Clock::time_point sent(std::uint32_t tick) const { return sent_[tick]; }
  Clock::time_point received(std::uint32_t tick) {
    std::lock_guard lock(mutex_);
    return received_[tick];
  }

 private:
  Probe(std::vector<InputState> inputs, std::size_t n_ticks)
      : inputs_(std::move(inputs)), sent_(n_ticks), received_(n_ticks), versions_(n_ticks) {}

  void on_prediction(const msg::RelocationPrediction& prediction) {
    const auto now = Clock::now();
    const std::uint32_t tick = prediction.tick();
    std::lock_guard lock(mutex_);
    if (prediction.request_id() != 0 || tick >= received_.size()) return;
    received_[tick] = now;
    versions_[tick] = prediction.model_version();
    ++n_received_;
    answered_.notify_all();
  }

  std::vector<InputState> inputs_;
  std::vector<Clock::time_point> sent_;  // bench thread only
  std::mutex mutex_;
  std::condition_variable answered_;
  std::vector<Clock::time_point> received_;
  std::vector<std::uint32_t> versions_;
  std::uint32_t n_received_ = 0;
  // Last, so the reader goes first: its callback uses the members above.
  std::unique_ptr<dds::Writer<msg::ModelSnapshotPubSubType>> snapshots_;
  std::unique_ptr<dds::Writer<msg::GraphStatePubSubType>> states_;
  std::unique_ptr<dds::Reader<msg::RelocationPredictionPubSubType>> predictions_;
};

// The PredictService on its own participant and thread, for --predict in-process.
class InProcessPredictor {
 public:
  static Result<std::unique_ptr<InProcessPredictor>> create(dds::DdsConfig dds,
                                                            const std::string& data_dir) {
    dds.participant_name = "bench-predict";
    auto ctx = dds::ServiceContext::create(dds);
    if (!ctx) return ctx.error();
    services::PredictConfig config;
    config.data_dir = data_dir;
    auto service = services::PredictService::create(**ctx, config);
    if (!service) return service.error();
    return std::unique_ptr<InProcessPredictor>(
        new InProcessPredictor(std::move(*ctx), std::move(*service)));
  }
  ~InProcessPredictor() {
    stop_ = true;
    thread_.join();
  }
  InProcessPredictor(const InProcessPredictor&) = delete;
  InProcessPredictor& operator=(const InProcessPredictor&) = delete;

 private:
  InProcessPredictor(std::unique_ptr<dds::ServiceContext> ctx,
                     std::unique_ptr<services::PredictService> service)
      : ctx_(std::move(ctx)), service_(std::move(service)), thread_([this] { serve(); }) {}

  void serve() {
    if (auto ran = service_->run(stop_); !ran) {
      spdlog::error("bench_latency: the predict service failed: {}", ran.error().message);
    }
  }

  std::atomic<bool> stop_{false};
  std::unique_ptr<dds::ServiceContext> ctx_;
  std::unique_ptr<services::PredictService> service_;
  std::thread thread_;
};

double load_average() {
  double load = 0;
  std::ifstream("/proc/loadavg") >> load;
  return load;
}

Result<Figures> measure(Probe& probe, const LatencyConfig& config) {
  const auto timeout = std::chrono::milliseconds(static_cast<long>(config.timeout_s * 1000));
  std::uint32_t tick = 0;
  int n_warm = 0;
  while (n_warm < kWarmStates) {
    if (tick == kMaxWarmupStates) {
      return make_error(ErrorCode::kState, "{} states answered without the bench's model",
                        kMaxWarmupStates);
    }
    if (auto written = probe.write_state(tick); !written) return written.error();
    if (!probe.wait_answered(++tick, timeout)) {
      return make_error(ErrorCode::kState, "state {} not answered within {} s", tick - 1,
                        config.timeout_s);
    }
    if (probe.model_version_of(tick - 1) == 1) ++n_warm;
  }

  const std::uint32_t first_paced = tick;
  const auto period = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(1.0 / config.rate_hz));
  const auto start = Clock::now();
  for (int k = 0; k < config.n_states; ++k, ++tick) {
    std::this_thread::sleep_until(start + k * period);
    if (auto written = probe.write_state(tick); !written) return written.error();
  }
  if (!probe.wait_answered(tick, timeout)) {
    return make_error(ErrorCode::kState, "paced states: no prediction for {} s", config.timeout_s);
  }
  std::vector<double> latencies_us;
  for (std::uint32_t t = first_paced; t < tick; ++t) {
    latencies_us.push_back(
        std::chrono::duration<double, std::micro>(probe.received(t) - probe.sent(t)).count());
  }
  std::sort(latencies_us.begin(), latencies_us.end());

  const std::uint32_t first_burst = tick;
  for (int k = 0; k < config.n_burst; ++k, ++tick) {
    if (auto written = probe.write_state(tick); !written) return written.error();
  }
  if (!probe.wait_answered(tick, timeout)) {
    return make_error(ErrorCode::kState, "burst states: no prediction for {} s", config.timeout_s);
  }
  const double burst_s =
      std::chrono::duration<double>(probe.received(tick - 1) - probe.sent(first_burst)).count();
  return Figures{latencies_us[latencies_us.size() / 2],
                 latencies_us[latencies_us.size() * 99 / 100], latencies_us.back(),
                 config.n_burst / burst_s};
}

Status run(dds::CommonOptions& common, const LatencyConfig& config) {
  if (auto applied = dds::apply_common_options(common); !applied) return applied;
  if (config.rate_hz <= 0 || config.n_states < 1 || config.n_burst < 1) {
    return make_error(ErrorCode::kConfig, "--rate, --states and --burst must be positive");
  }
  // One identity cannot write both the trainer's snapshots and the graph's states.
  if (!common.dds.security.dir.empty()) {
    return make_error(ErrorCode::kConfig,
                      "bench_latency runs unsecured (bench_security measures what DDS Security "
                      "costs)");
  }
  auto dataset = scene::load_dataset(config.data_dir);
  if (!dataset) return dataset.error();
  auto snapshot = make_snapshot(dataset->vocabulary, config.checkpoint);
  if (!snapshot) return snapshot.error();
  auto inputs = input_states(*dataset, config.data_dir);
  if (!inputs) return inputs.error();

  auto ctx = dds::ServiceContext::create(common.dds);
  if (!ctx) return ctx.error();
  const auto n_ticks =
      static_cast<std::size_t>(kMaxWarmupStates + config.n_states + config.n_burst);
  auto probe = Probe::create(**ctx, std::move(*inputs), n_ticks);
  if (!probe) return probe.error();
  std::unique_ptr<InProcessPredictor> predictor;
  if (!config.external) {
    auto created = InProcessPredictor::create(common.dds, config.data_dir);
    if (!created) return created.error();
    predictor = std::move(*created);
  }
  if (!(*probe)->wait_for_predictor(
          std::chrono::milliseconds(static_cast<long>(config.timeout_s * 1000)))) {
    return make_error(ErrorCode::kState,
                      "no predictor matched within {} s (is streak-predict up with the same "
                      "--data, --domain and --transport?)",
                      config.timeout_s);
  }
  if (auto published = (*probe)->publish_model(*snapshot); !published) return published;
  const double load = load_average();
  auto figures = measure(**probe, config);
  if (!figures) return figures.error();

  const std::string label =
      !config.label.empty()
          ? config.label
          : common.transport + (config.external ? ", other process" : ", in-process");
  if (config.header) {
    std::printf(
        "| setup | paced states/s | states | latency p50 (us) | p99 (us) | max (us) | "
        "predictions/s at full speed | load (1 min) |\n|---|---|---|---|---|---|---|---|\n");
  }
  std::printf("| %s | %g | %d | %.0f | %.0f | %.0f | %.0f | %.2f |\n", label.c_str(),
              config.rate_hz, config.n_states, figures->p50_us, figures->p99_us, figures->max_us,
              figures->predictions_per_s, load);
  std::fflush(stdout);
  return ok_status();
}

}  // namespace
}  // namespace streak::bench

int main(int argc, char** argv) {
  CLI::App app{"Graph state -> prediction latency and throughput through streak-predict.",
               "bench_latency"};
  streak::dds::CommonOptions common;
  streak::bench::LatencyConfig config;
  std::string predict = "in-process";
  streak::dds::add_common_options(app, common, "bench-latency");
  app.add_option("--data", config.data_dir, "dataset directory (vocabulary and states)")
      ->required();
  app.add_option("--predict", predict,
                 "in-process (the service in this process) or external (a streak-predict with "
                 "the same --data, --domain and transport)")
      ->check(CLI::IsMember({"in-process", "external"}))
      ->capture_default_str();
  app.add_option(
      "--checkpoint", config.checkpoint,
      "trainer checkpoint (session_K.ckpt) for the model; none: a GTM seeded with 1, whose "
      "rollouts end early (every object moves)");
  app.add_option("--rate", config.rate_hz,
                 "paced states per second (below the full-speed rate, or the latency is the "
                 "queue's)")
      ->capture_default_str();
  app.add_option("--states", config.n_states, "paced states timed")->capture_default_str();
  app.add_option("--burst", config.n_burst, "states written back to back for the throughput")
      ->capture_default_str();
  app.add_option("--timeout", config.timeout_s,
                 "seconds for the predictor to match, and at most between two predictions")
      ->capture_default_str();
  app.add_option("--label", config.label, "first cell of the row (default: transport and mode)");
  app.add_flag("!--no-header", config.header, "print the row only");
  return streak::dds::run_main(app, argc, argv, [&]() -> streak::Status {
    config.external = predict == "external";
    return streak::bench::run(common, config);
  });
}
