# SPDX-License-Identifier: Apache-2.0
# Hostile peers against the secured pipeline: streak-launch with DDS Security while a spoofer, a
# churn of participants, a robot of another household and writers of forged versions and
# positions share the domain; the result must equal the offline learning core's.
streak_add_gtest(NAME hostile_tests SOURCES hostile_test.cpp
  DEPS streak_child_process streak_store streak_learn streak_robot_sim streak_test_support
  LABELS integration)
streak_use_make_certs(hostile_tests)
target_compile_definitions(hostile_tests PRIVATE STREAK_LAUNCH_EXE="$<TARGET_FILE:streak-launch>"
  STREAK_BUILD_DIR="${CMAKE_BINARY_DIR}" STREAK_SPOOFER="$<TARGET_FILE:test-spoofer>")
add_dependencies(hostile_tests streak-launch streak-ingest streak-graph streak-buffer streak-train
  streak-predict streak-robot-sim streak-experiment test-spoofer)
