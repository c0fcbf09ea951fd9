# SPDX-License-Identifier: Apache-2.0
# Unit tests of the robot simulator without a participant: the robot calendar, and what
# RobotScript plays from a synthetic dataset checked against its rows.
streak_add_gtest(NAME robot_sim_tests SOURCES robot_calendar_test.cpp robot_script_test.cpp
  DEPS streak_robot_sim streak_test_support LABELS unit)
target_include_directories(robot_sim_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/integration/support)
