# SPDX-License-Identifier: Apache-2.0
# The runtime dispatch of streak_model's copies (kernel_dispatch_test.cpp), through a probe that
# prints which copy it ran.
streak_add_executable(NAME kernel_isa_probe
  SOURCES kernel_isa_probe.cpp
  DEPS streak_model)
target_include_directories(kernel_isa_probe PRIVATE ${PROJECT_SOURCE_DIR}/tests/numeric/model)
streak_add_gtest(NAME kernel_dispatch_tests
  SOURCES kernel_dispatch_test.cpp
  LABELS unit)
add_dependencies(kernel_dispatch_tests kernel_isa_probe)
string(REPLACE ";" "," dispatch_levels "${STREAK_DISPATCH_LEVELS}")
target_compile_definitions(kernel_dispatch_tests PRIVATE
  STREAK_DISPATCH_LEVELS="${dispatch_levels}"
  STREAK_KERNEL_ISA_PROBE="$<TARGET_FILE:kernel_isa_probe>")
