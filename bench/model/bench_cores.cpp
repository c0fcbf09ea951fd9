// SPDX-License-Identifier: Apache-2.0
// Can a second core share one training step? The backward's two big GEMMs (gtm_backward.cpp:
// dW_eff = G^T H and dH += G W_eff, G = dL/d[P_v | P_u] N^2 x 2h, H = h1 N^2 x h) are independent,
// so one could run on a worker thread. That pays only if the worker reads G and H, which the
// calling thread has just written, fast enough. Three ways, each after the caller rewrites G and
// H as the backward does:
//   both on the caller (what the step does), the first on a pinned worker beside the caller's
//   second (the split), and the first on the worker, then the second on the caller (the cost of
//   moving the data alone). On the 2-vCPU VM of docs/measurements.md the split took about twice
//   as long as both on one core: the cores do not share the step's ~3 MB working set cheaply.
#include <pthread.h>

#include <atomic>
#include <thread>

#include <Eigen/Core>
#include <benchmark/benchmark.h>
#include <sched.h>

#include "streak/model/param_layout.hpp"

namespace {

constexpr Eigen::Index kPairs = 108 * 108;  // N^2 at HOMER size
constexpr Eigen::Index kHidden = streak::model::kHidden;

void pin_to_cpu(int cpu) {
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  pthread_setaffinity_np(pthread_self(), sizeof(set), &set);
}

struct Step {
  Eigen::MatrixXf grad_vu = Eigen::MatrixXf::Random(kPairs, 2 * kHidden);  // G
  Eigen::MatrixXf h1 = Eigen::MatrixXf::Random(kPairs, kHidden);           // H
  Eigen::MatrixXf w_eff = Eigen::MatrixXf::Random(2 * kHidden, kHidden);
  Eigen::MatrixXf grad_w_eff = Eigen::MatrixXf::Zero(2 * kHidden, kHidden);
  Eigen::MatrixXf grad_h1 = Eigen::MatrixXf::Zero(kPairs, kHidden);

  void write_inputs() {  // the caller produces G and H
    grad_vu.array() *= 0.5f;
    h1.array() *= 0.5f;
  }
  void first() { grad_w_eff.noalias() = grad_vu.transpose() * h1; }
  void second() { grad_h1.noalias() += grad_vu * w_eff; }
};

// A worker spinning on a request counter, running step.first() for each request.
class Worker {
 public:
  explicit Worker(Step& step)
      : thread_([this, &step] {
          pin_to_cpu(1);
          std::int64_t seen = 0;
          while (!stop_.load(std::memory_order_acquire)) {
            const std::int64_t wanted = requested_.load(std::memory_order_acquire);
            if (wanted == seen) continue;
            step.first();
            seen = wanted;
            finished_.store(seen, std::memory_order_release);
          }
        }) {}
  ~Worker() {
    stop_.store(true, std::memory_order_release);
    thread_.join();
  }
  void start() { requested_.fetch_add(1, std::memory_order_acq_rel); }
  void wait() const {
    const std::int64_t wanted = requested_.load(std::memory_order_acquire);
    while (finished_.load(std::memory_order_acquire) != wanted) {
    }
  }

 private:
  std::atomic<std::int64_t> requested_{0};
  std::atomic<std::int64_t> finished_{0};
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

void BM_BackwardGemms_OneCore(benchmark::State& state) {
  pin_to_cpu(0);
  Step step;
  for (auto _ : state) {
    step.write_inputs();
    step.first();
    step.second();
    benchmark::DoNotOptimize(step.grad_h1.data());
  }
}
BENCHMARK(BM_BackwardGemms_OneCore)->Unit(benchmark::kMicrosecond);

// The first GEMM on the worker: beside the caller's second (overlap) or before it.
void run_with_worker(benchmark::State& state, bool overlap) {
  if (std::thread::hardware_concurrency() < 2) {
    state.SkipWithError("needs two cores");
    return;
  }
  pin_to_cpu(0);
  Step step;
  Worker worker(step);
  for (auto _ : state) {
    step.write_inputs();
    worker.start();
    if (!overlap) worker.wait();
    step.second();
    worker.wait();
    benchmark::DoNotOptimize(step.grad_h1.data());
  }
}

void BM_BackwardGemms_Split(benchmark::State& state) { run_with_worker(state, true); }
BENCHMARK(BM_BackwardGemms_Split)->Unit(benchmark::kMicrosecond);

void BM_BackwardGemms_MovedThenLocal(benchmark::State& state) { run_with_worker(state, false); }
BENCHMARK(BM_BackwardGemms_MovedThenLocal)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
