# SPDX-License-Identifier: Apache-2.0
# The launcher's service command lines: every setting arrives, numbers without loss.
streak_add_gtest(NAME launch_tests SOURCES service_args_test.cpp DEPS streak_service_args
  LABELS unit)
