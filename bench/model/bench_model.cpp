// SPDX-License-Identifier: Apache-2.0
// Benchmarks of the GTM at HOMER size (N = 108, 77 evaluated rows, a synthetic one-hot state where
// every non-room node has one parent): one training step (forward + backward + Adam), one
// forward pass, and a 12-step rollout that feeds each step's soft output back as edges
// (algorithm.md section 5). Targets on the 2-vCPU machine: step <= 2 ms, forward <= 0.5 ms.
#include <random>
#include <string>

#include <benchmark/benchmark.h>

#include "streak/model/edges.hpp"
#include "streak/model/gtm.hpp"
#include "streak/model/kernel_isa.hpp"
#include "streak/model/trainer.hpp"
#include "synthetic_scene.hpp"

namespace streak::model {
namespace {

constexpr std::int32_t kNodes = 108;
constexpr int kRolloutSteps = 12;
constexpr double kStepMin = 10.0;

struct Fixture {
  Fixture() : scene(testing::make_synthetic_scene(kNodes, 1)), model(mask(), 42) {
    std::mt19937_64 rng(7);
    sample = scene.random_sample(rng);
    edges = one_hot_edges<float>(sample.before);
  }
  DynamicMask mask() const { return DynamicMask::from_movable(scene.movable); }

  testing::SyntheticScene scene;
  Gtm<float> model;
  scene::Sample sample;
  Eigen::MatrixXf edges;  // N x N
};

void BM_TrainStep(benchmark::State& state) {
  Fixture fixture;
  GtmTrainer trainer(fixture.model);
  for (auto _ : state) benchmark::DoNotOptimize(trainer.train_step(fixture.sample));
  state.counters["evaluated_rows"] = fixture.model.mask().n_evaluated();
}
BENCHMARK(BM_TrainStep)->Unit(benchmark::kMillisecond);

void BM_Forward(benchmark::State& state) {
  Fixture fixture;
  for (auto _ : state) {
    const auto& output = fixture.model.forward(fixture.edges, fixture.sample.time_min);
    benchmark::DoNotOptimize(output.probabilities.data());
  }
}
BENCHMARK(BM_Forward)->Unit(benchmark::kMillisecond);

void BM_Rollout12(benchmark::State& state) {
  Fixture fixture;
  Eigen::MatrixXf edges(kNodes, kNodes);
  for (auto _ : state) {
    edges = fixture.edges;
    for (int step = 0; step < kRolloutSteps; ++step) {
      const double time = fixture.sample.time_min + kStepMin * step;
      edges = fixture.model.forward(edges, time).probabilities;
    }
    benchmark::DoNotOptimize(edges.data());
  }
}
BENCHMARK(BM_Rollout12)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace streak::model

int main(int argc, char** argv) {
  // In the report's context block: which compiled copy of the model ran (kernel_isa.hpp).
  benchmark::AddCustomContext("streak_kernel_isa", std::string(streak::model::kernel_isa()));
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
