# SPDX-License-Identifier: Apache-2.0
# streak-robot-sim: dataset households played as a robot's observations and clock. What the robot
# reports and when (RobotScript) is in the library without a participant, for the unit tests.
add_library(streak_robot_sim robot_calendar.cpp robot_script.cpp played_days.cpp
  robot_simulator.cpp robot_command_line.cpp)
target_include_directories(streak_robot_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(streak_robot_sim PUBLIC streak_dds streak_scene fmt::fmt)
streak_target_options(streak_robot_sim)
streak_add_executable(NAME streak-robot-sim SOURCES main.cpp DEPS streak_robot_sim)
