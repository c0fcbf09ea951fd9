# SPDX-License-Identifier: Apache-2.0
# The launcher's service command lines (every setting arrives, numbers without loss), its
# supervisor (crashed children restarted within a budget) and its report of the online scores.
streak_add_gtest(NAME launch_tests
  SOURCES service_args_test.cpp supervisor_test.cpp score_report_test.cpp
  DEPS streak_service_args streak_child_process streak_score_report streak_test_support
       streak_buffer_service streak_train_service streak_predict_service streak_graph_service
       streak_ingest_service streak_robot_sim
       GTest::gmock
  LABELS unit)
