# SPDX-License-Identifier: Apache-2.0
# bench_model: GTM training step, forward pass and 12-step rollout at N = 108. The synthetic
# HOMER-like scene comes from the numeric tests' support header.
streak_add_executable(NAME bench_model
  SOURCES bench_model.cpp
  DEPS streak_model benchmark::benchmark)
target_include_directories(bench_model PRIVATE ${PROJECT_SOURCE_DIR}/tests/numeric/model)

# bench_cores: whether a worker thread on the second core can take one of the step's GEMMs.
streak_add_executable(NAME bench_cores
  SOURCES bench_cores.cpp
  DEPS streak_model benchmark::benchmark Threads::Threads)
