# SPDX-License-Identifier: Apache-2.0
# The chaos test: streak-launch with --chaos SIGKILLs each of the five services once at a seeded
# moment and its supervisor restarts them; the outcome must equal an uninterrupted run (dataset
# mode), or the offline core fed the simulated robot's days (live mode).
streak_add_gtest(NAME chaos_tests SOURCES chaos_test.cpp
  DEPS streak_child_process streak_store streak_learn streak_robot_sim streak_test_support
  LABELS integration)
target_compile_definitions(chaos_tests PRIVATE STREAK_LAUNCH_EXE="$<TARGET_FILE:streak-launch>"
  STREAK_BUILD_DIR="${CMAKE_BINARY_DIR}")
add_dependencies(chaos_tests streak-launch streak-ingest streak-graph streak-buffer streak-train
  streak-predict streak-robot-sim streak-experiment)
