# SPDX-License-Identifier: Apache-2.0
# Unit tests of streak_store: what BufferStore refuses to open or to store; ScoreStore's round trip
# and upsert.
streak_add_gtest(NAME store_tests SOURCES buffer_store_test.cpp score_store_test.cpp
  DEPS streak_store streak_test_support GTest::gmock LABELS unit)
