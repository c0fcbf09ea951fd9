# SPDX-License-Identifier: Apache-2.0
# streak-echo: any pipeline topic as JSON lines. The JSON views of the messages and the topic
# table live in library streak_echo (used by the tool and its tests only).
add_library(streak_echo message_json.cpp topic_table.cpp echo.cpp)
target_include_directories(streak_echo PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(streak_echo PUBLIC streak_dds nlohmann_json::nlohmann_json fmt::fmt)
streak_target_options(streak_echo)
streak_add_executable(NAME streak-echo SOURCES main.cpp DEPS streak_echo)
