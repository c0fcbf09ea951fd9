// SPDX-License-Identifier: Apache-2.0
// Benchmarks of streak_learn at HOMER size (N = 108, the synthetic HOMER-like scene of the model's
// numeric tests):
//   - buffer curation over 30,000 samples (5 sessions x 6,000): ranking by distance to each
//     session's mean feature plus the quotas of both rules (features given);
//   - the features f(s) of one sample (one forward pass): a rebuild costs this per candidate;
//   - one STREAK training step through train_session (forward, backward, penalty gradient,
//     Adam), timed over a chunk of 540 samples; the counters extrapolate to one 50-epoch session
//     over 5,400 samples. The real session wall times are in the experiment's Table IV.
#include <chrono>
#include <random>

#include <benchmark/benchmark.h>

#include "streak/learn/buffer_quota.hpp"
#include "streak/learn/consolidation.hpp"
#include "streak/learn/curation.hpp"
#include "streak/learn/session_training.hpp"
#include "streak/model/trainer.hpp"
#include "synthetic_scene.hpp"

namespace streak::learn {
namespace {

constexpr std::int32_t kNodes = 108;
constexpr std::int32_t kSessions = 5;
constexpr std::int32_t kSamplesPerSession = 6000;
constexpr std::int32_t kChunk = 540;
constexpr double kSessionSamples = 5400.0;
constexpr double kEpochs = 50.0;

void BM_CurationRankAndQuotas30k(benchmark::State& state) {
  std::mt19937_64 rng(3);
  std::normal_distribution<float> normal(0.0f, 1.0f);
  std::vector<Eigen::MatrixXf> features;
  for (std::int32_t s = 0; s < kSessions; ++s) {
    Eigen::MatrixXf f(model::kFeatureLength, kSamplesPerSession);
    for (Eigen::Index i = 0; i < f.size(); ++i) f.data()[i] = normal(rng);
    features.push_back(std::move(f));
  }
  const BufferConfig paper{};
  const BufferConfig geometric{.rule = BufferRule::kGeometric};
  std::int64_t kept = 0;
  for (auto _ : state) {
    for (std::int32_t s = 0; s < kSessions; ++s) {
      const std::vector<std::int32_t> order =
          rank_by_centroid(features[static_cast<std::size_t>(s)]);
      const std::int32_t age = kSessions - s;
      kept = buffer_quota(paper, kSamplesPerSession, age) +
             buffer_quota(geometric, kSamplesPerSession, age);
      benchmark::DoNotOptimize(order.data());
      benchmark::DoNotOptimize(kept);
    }
  }
  state.counters["samples"] = kSessions * kSamplesPerSession;
  state.SetItemsProcessed(state.iterations() * kSessions * kSamplesPerSession);
}
BENCHMARK(BM_CurationRankAndQuotas30k)->Unit(benchmark::kMillisecond);

struct Scene {
  Scene() : scene(model::testing::make_synthetic_scene(kNodes, 1)) {
    std::mt19937_64 rng(7);
    for (std::int32_t i = 0; i < kChunk; ++i) samples.push_back(scene.random_sample(rng));
    for (std::int32_t i = 0; i < kChunk; ++i) {
      items.push_back(
          SessionSample{SampleKey{0, i / 108, i % 108}, &samples[static_cast<std::size_t>(i)]});
    }
  }
  model::DynamicMask mask() const { return model::DynamicMask::from_movable(scene.movable); }

  model::testing::SyntheticScene scene;
  std::vector<scene::Sample> samples;
  std::vector<SessionSample> items;
};

void BM_SampleFeatures(benchmark::State& state) {
  Scene s;
  model::Gtm<float> gtm(s.mask(), 42);
  const std::span<const SessionSample> one(s.items.data(), 1);
  double seconds = 0.0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    const Eigen::MatrixXf f = sample_features(gtm, one);
    benchmark::DoNotOptimize(f.data());
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  // Wall seconds of the forward passes of a 30,000-sample rebuild at this rate.
  state.counters["rebuild_30k_s"] = seconds / static_cast<double>(state.iterations()) * 30000.0;
}
BENCHMARK(BM_SampleFeatures)->Unit(benchmark::kMicrosecond);

// One epoch over a 540-sample chunk with the consolidation penalty active (the STREAK step).
void BM_StreakTrainChunk(benchmark::State& state) {
  Scene s;
  model::Gtm<float> gtm(s.mask(), 42);
  model::GtmTrainer trainer(gtm);
  Consolidation consolidation;
  consolidation.consolidate(Eigen::VectorXf::Constant(gtm.n_params(), 1e-3f), gtm.params());
  TrainingOrder order = TrainingOrder::fixed(s.items);
  double seconds = 0.0;
  for (auto _ : state) {
    const SessionTrainingResult result = train_session(trainer, order, &consolidation, 1);
    benchmark::DoNotOptimize(result.n_steps);
    seconds += result.seconds;
  }
  // Wall milliseconds per step and the extrapolation to 50 epochs x 5,400 samples, in minutes.
  const double step_s = seconds / static_cast<double>(state.iterations()) / kChunk;
  state.counters["ms_per_step"] = step_s * 1e3;
  state.counters["session_50x5400_min"] = step_s * kSessionSamples * kEpochs / 60.0;
}
BENCHMARK(BM_StreakTrainChunk)->Unit(benchmark::kMillisecond)->MinTime(3.0);

}  // namespace
}  // namespace streak::learn

BENCHMARK_MAIN();
