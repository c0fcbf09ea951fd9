# SPDX-License-Identifier: Apache-2.0
# Helpers shared by the DDS integration tests.
add_library(streak_test_support INTERFACE)
target_include_directories(streak_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(streak_test_support INTERFACE streak_dds streak_scene)
