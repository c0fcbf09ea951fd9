# SPDX-License-Identifier: Apache-2.0
# bench_learn: buffer curation over 30,000 samples, per-sample features, and a STREAK training
# chunk extrapolated to one 50-epoch session over 5,400 samples (N = 108). The synthetic
# HOMER-like scene comes from the model's numeric-test support header.
streak_add_executable(NAME bench_learn
  SOURCES bench_learn.cpp
  DEPS streak_learn benchmark::benchmark)
target_include_directories(bench_learn PRIVATE ${PROJECT_SOURCE_DIR}/tests/numeric/model)
