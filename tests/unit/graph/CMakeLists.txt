# SPDX-License-Identifier: Apache-2.0
# The graph service's checkpoint log: what is kept, where a restart continues, the file.
streak_add_gtest(NAME graph_tests SOURCES checkpoint_log_test.cpp
  DEPS streak_graph_service streak_test_support LABELS unit)
