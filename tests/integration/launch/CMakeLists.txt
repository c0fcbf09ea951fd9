# SPDX-License-Identifier: Apache-2.0
# Multi-process: the launcher runs the five services as processes on a tiny synthetic dataset,
# must exit 0, print the predictions, the tables and every day's online score (with its plot), and
# leave no service running; secured by
# default, it makes its certificates into the output folder first.
add_test(NAME launcher_tiny_dataset
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/launcher_tiny_dataset.sh ${CMAKE_BINARY_DIR}
          $<TARGET_FILE:streak-launch> $<TARGET_FILE:streak-dataset>)
set_tests_properties(launcher_tiny_dataset PROPERTIES LABELS integration TIMEOUT 300)
# The same run with the ROS 2 names (STREAK_NAMING=ros2), secured: the permissions streak-launch
# has generated grant rt/streak/... to each service.
add_test(NAME launcher_tiny_dataset_ros2
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/launcher_tiny_dataset.sh ${CMAKE_BINARY_DIR}
          $<TARGET_FILE:streak-launch> $<TARGET_FILE:streak-dataset> 210)
set_tests_properties(launcher_tiny_dataset_ros2 PROPERTIES LABELS integration TIMEOUT 300
  ENVIRONMENT STREAK_NAMING=ros2)
