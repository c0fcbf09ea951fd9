# SPDX-License-Identifier: Apache-2.0
# The launcher's service command lines (every setting arrives, numbers without loss) and its
# supervisor (crashed children restarted within a budget).
streak_add_gtest(NAME launch_tests SOURCES service_args_test.cpp supervisor_test.cpp
  DEPS streak_service_args streak_child_process streak_test_support LABELS unit)
