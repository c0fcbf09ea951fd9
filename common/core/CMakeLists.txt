# SPDX-License-Identifier: Apache-2.0
# Header-only basics: the Result type and always-on checks.
add_library(streak_core INTERFACE)
target_include_directories(streak_core INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(streak_core INTERFACE fmt::fmt spdlog::spdlog nlohmann_json::nlohmann_json)
