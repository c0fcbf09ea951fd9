# SPDX-License-Identifier: Apache-2.0
# Unit tests of streak_dds without a participant: the checks a message from the wire must pass,
# the bounded inbox, the README's topic and QoS tables against the topic table and the code's
# QoS profiles and the ROS 2 mapping table against the names of --naming ros2, the wire names of
# both namings, and the executables' shared main (exit codes, the domain and the naming from the
# environment).
streak_add_gtest(NAME dds_tests SOURCES inbox_test.cpp naming_test.cpp readme_tables_test.cpp
  service_main_test.cpp wire_test.cpp
  DEPS streak_dds GTest::gmock LABELS unit)
target_compile_definitions(dds_tests PRIVATE STREAK_README="${PROJECT_SOURCE_DIR}/README.md"
  STREAK_ROS2_MSGS="${PROJECT_SOURCE_DIR}/ros2/streak_msgs/msg")
