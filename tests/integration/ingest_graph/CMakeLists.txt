# SPDX-License-Identifier: Apache-2.0
streak_add_gtest(NAME ingest_graph_tests SOURCES ingest_graph_test.cpp live_ingest_test.cpp
  DEPS streak_ingest_service streak_graph_service streak_test_support GTest::gmock
  LABELS integration)
