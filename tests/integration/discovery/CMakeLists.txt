# SPDX-License-Identifier: Apache-2.0
streak_add_gtest(NAME discovery_tests SOURCES discovery_test.cpp
  DEPS streak_test_support LABELS integration)
