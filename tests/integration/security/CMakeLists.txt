# SPDX-License-Identifier: Apache-2.0
# DDS Security end to end: certificates made by deploy/security/make-certs.sh at test time, and a
# participant of another process that spoofs a GUID prefix (test-spoofer).
add_executable(test-spoofer spoofer_main.cpp)
target_link_libraries(test-spoofer PRIVATE fastrtps fastcdr)
streak_target_options(test-spoofer)
streak_add_gtest(NAME security_tests SOURCES security_test.cpp
  DEPS streak_test_support streak_child_process LABELS integration)
streak_use_make_certs(security_tests)
add_dependencies(security_tests test-spoofer)
target_compile_definitions(security_tests PRIVATE STREAK_SPOOFER="$<TARGET_FILE:test-spoofer>")
