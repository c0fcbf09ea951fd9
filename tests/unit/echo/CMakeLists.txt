# SPDX-License-Identifier: Apache-2.0
streak_add_gtest(NAME echo_tests SOURCES message_json_test.cpp echo_test.cpp
  DEPS streak_echo streak_test_support LABELS unit)
target_include_directories(echo_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/integration/support)
