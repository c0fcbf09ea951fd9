# SPDX-License-Identifier: Apache-2.0
streak_add_gtest(NAME train_tests SOURCES train_test.cpp
  DEPS streak_train_service streak_test_support LABELS integration)
