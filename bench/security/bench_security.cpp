// SPDX-License-Identifier: Apache-2.0
// What DDS Security costs, between two participants of one process over loopback, unsecured and
// with the graph and predict identities of a make-certs.sh folder:
//   - latency: a graph state of N = 108 parents written, until the reader's callback has it
//     (the DDS share of graph-state -> prediction; the rollout itself does not change), median
//     and 99th percentile over --states writes, one at a time;
//   - throughput: --samples training samples (2 x 108 parents) written back to back, until the
//     reader has them all.
//   bash deploy/security/make-certs.sh --tool build/tools/security/streak-security /tmp/sec
//   build/bench/security/bench_security --security /tmp/sec
// The default governance does not sign every RTPS message (rtps_protection_kind NONE); a folder
// made with make-certs.sh --rtps-protection SIGN gives the cost with it, to compare run by run.
#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <vector>

#include <CLI/CLI.hpp>

#include "streak/dds/reader.hpp"
#include "streak/dds/writer.hpp"

namespace streak::dds {
namespace {

using Clock = std::chrono::steady_clock;
constexpr std::size_t kNodes = 108;
constexpr auto kWait = std::chrono::seconds(30);

// Counts what a reader got and lets the bench wait for a count.
class Arrivals {
 public:
  void add() {
    std::lock_guard lock(mutex_);
    ++n_;
    changed_.notify_all();
  }
  bool wait_for(std::uint64_t n) {
    std::unique_lock lock(mutex_);
    return changed_.wait_for(lock, kWait, [&] { return n_ >= n; });
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  std::uint64_t n_ = 0;
};

struct Cost {
  double latency_median_us = 0;
  double latency_p99_us = 0;
  double samples_per_s = 0;
};

Result<std::unique_ptr<ServiceContext>> participant(int domain, const std::string& security,
                                                    const std::string& identity) {
  DdsConfig config;
  config.domain_id = domain;
  config.transport = Transport::kLoopback;
  config.participant_name = "bench-" + identity;
  if (!security.empty()) config.security = {security, identity};
  return ServiceContext::create(config);
}

Result<Cost> measure(int domain, const std::string& security, int n_states, int n_samples) {
  auto graph = participant(domain, security, "graph");
  if (!graph) return graph.error();
  auto predict = participant(domain, security, "predict");
  if (!predict) return predict.error();
  auto buffer = participant(domain, security, "buffer");
  if (!buffer) return buffer.error();
  Arrivals states_in, samples_in;
  auto state_reader = Reader<msg::GraphStatePubSubType>::create(
      **predict, topics::kGraphStates, [&](msg::GraphState&&) { states_in.add(); });
  auto sample_reader = Reader<msg::TrainingSamplePubSubType>::create(
      **buffer, topics::kSamples, [&](msg::TrainingSample&&) { samples_in.add(); });
  auto states = Writer<msg::GraphStatePubSubType>::create(**graph, topics::kGraphStates);
  auto samples = Writer<msg::TrainingSamplePubSubType>::create(**graph, topics::kSamples);
  if (!state_reader || !sample_reader || !states || !samples) {
    return make_error(ErrorCode::kDds, "cannot create the bench's readers and writers");
  }
  if (!(*states)->wait_for_readers(1, kWait) || !(*samples)->wait_for_readers(1, kWait)) {
    return make_error(ErrorCode::kDds, "the bench's readers did not match");
  }
  msg::GraphState state;
  state.parent(std::vector<std::int16_t>(kNodes, 1));
  std::vector<double> latencies_us;
  for (int k = 0; k < n_states; ++k) {
    state.tick(static_cast<std::uint32_t>(k));
    const auto start = Clock::now();
    if (auto written = (*states)->write(state); !written) return written.error();
    if (!states_in.wait_for(static_cast<std::uint64_t>(k) + 1)) {
      return make_error(ErrorCode::kDds, "graph state {} did not arrive", k);
    }
    latencies_us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - start).count());
  }
  std::sort(latencies_us.begin(), latencies_us.end());
  msg::TrainingSample sample;
  sample.before(std::vector<std::int16_t>(kNodes, 1));
  sample.after(std::vector<std::int16_t>(kNodes, 2));
  const auto start = Clock::now();
  for (int k = 0; k < n_samples; ++k) {
    sample.index_in_day(static_cast<std::uint32_t>(k));
    if (auto written = (*samples)->write(sample); !written) return written.error();
  }
  if (!samples_in.wait_for(static_cast<std::uint64_t>(n_samples))) {
    return make_error(ErrorCode::kDds, "not every training sample arrived");
  }
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return Cost{latencies_us[latencies_us.size() / 2], latencies_us[latencies_us.size() * 99 / 100],
              n_samples / seconds};
}

}  // namespace
}  // namespace streak::dds

int main(int argc, char** argv) {
  CLI::App app{"Latency and throughput over loopback with and without DDS Security.",
               "bench_security"};
  std::string security;
  int domain = 201;
  int n_states = 500;
  int n_samples = 5000;
  app.add_option("--security", security, "folder made by deploy/security/make-certs.sh")
      ->required();
  app.add_option("--domain", domain, "first of the two DDS domains used")->capture_default_str();
  app.add_option("--states", n_states, "graph states timed one by one")->capture_default_str();
  app.add_option("--samples", n_samples, "training samples streamed")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  std::printf(
      "| DDS Security | state latency median (us) | p99 (us) | samples/s |\n|---|---|---|---|\n");
  for (const bool secured : {false, true}) {
    auto cost = streak::dds::measure(domain + (secured ? 1 : 0), secured ? security : "", n_states,
                                     n_samples);
    if (!cost) {
      std::fprintf(stderr, "bench_security: %s\n", cost.error().message.c_str());
      return 1;
    }
    std::printf("| %s | %.0f | %.0f | %.0f |\n", secured ? "on" : "off", cost->latency_median_us,
                cost->latency_p99_us, cost->samples_per_s);
  }
  return 0;
}
