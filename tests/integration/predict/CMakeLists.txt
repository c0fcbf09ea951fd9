# SPDX-License-Identifier: Apache-2.0
streak_add_gtest(NAME predict_tests SOURCES predict_test.cpp
  DEPS streak_predict_service streak_test_support LABELS integration)
