# SPDX-License-Identifier: Apache-2.0
# Unit tests of streak_scene: readers, validation, day assembly, deltas, raw sparsify, synthetic
# households, and the HOMER counts (skipped when ../shared/homer is absent).
streak_add_gtest(NAME scene_tests
  SOURCES
    day_assembler_test.cpp
    delta_test.cpp
    event_log_test.cpp
    homer_counts_test.cpp
    live_days_test.cpp
    raw_reader_test.cpp
    synthetic_test.cpp
    vocabulary_test.cpp
  DEPS streak_scene ZLIB::ZLIB GTest::gmock
  LABELS unit)
