# SPDX-License-Identifier: Apache-2.0
streak_add_gtest(NAME restart_tests SOURCES restart_test.cpp
  DEPS streak_child_process streak_store streak_learn streak_test_support LABELS integration)
target_compile_definitions(restart_tests PRIVATE
  STREAK_INGEST_EXE="$<TARGET_FILE:streak-ingest>" STREAK_GRAPH_EXE="$<TARGET_FILE:streak-graph>"
  STREAK_BUFFER_EXE="$<TARGET_FILE:streak-buffer>" STREAK_TRAIN_EXE="$<TARGET_FILE:streak-train>")
add_dependencies(restart_tests streak-ingest streak-graph streak-buffer streak-train)
