# SPDX-License-Identifier: Apache-2.0
# The ROS 2 interface package ros2/streak_msgs says what the IDL says: one .msg per IDL struct,
# field for field with the same wire types, and its CMakeLists.txt lists exactly those. Fails
# with the diff (and the command that regenerates them) when an IDL field is added without them.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
file(GLOB streak_idl_files ${PROJECT_SOURCE_DIR}/idl/*.idl)
add_test(NAME ros2_msgs_match_idl
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/ros2/idl_to_msg.py
          --check ${PROJECT_SOURCE_DIR}/ros2/streak_msgs ${streak_idl_files})
set_tests_properties(ros2_msgs_match_idl PROPERTIES LABELS unit)
