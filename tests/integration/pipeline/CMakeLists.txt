# SPDX-License-Identifier: Apache-2.0
streak_add_gtest(NAME pipeline_tests SOURCES pipeline_test.cpp live_pipeline_test.cpp
  DEPS streak_ingest_service streak_graph_service streak_buffer_service streak_train_service
       streak_predict_service streak_robot_sim streak_test_support LABELS integration)
# The secured case makes its certificates with the project's script.
streak_use_make_certs(pipeline_tests)
