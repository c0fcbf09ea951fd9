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
# ... and it refuses what a .msg cannot express, or a struct that is not @final, with the reason.
foreach(bad unmappable not_final)
  add_test(NAME ros2_msgs_refuse_${bad}
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/ros2/idl_to_msg.py
            --out ${CMAKE_CURRENT_BINARY_DIR}/refused_${bad} ${CMAKE_CURRENT_SOURCE_DIR}/${bad}.idl)
endforeach()
set_tests_properties(ros2_msgs_refuse_unmappable PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "'union' has no ROS 2 .msg form")
set_tests_properties(ros2_msgs_refuse_not_final PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "struct Loose is not @final")
