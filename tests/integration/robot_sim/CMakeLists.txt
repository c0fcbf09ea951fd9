# SPDX-License-Identifier: Apache-2.0
streak_add_gtest(NAME robot_sim_integration_tests SOURCES robot_sim_test.cpp
  DEPS streak_robot_sim streak_test_support LABELS integration)
