# SPDX-License-Identifier: Apache-2.0
streak_add_library(NAME buffer_service SOURCES buffer_service.cpp buffer_command_line.cpp
  DEPS streak_dds streak_scene streak_store streak_learn)
target_include_directories(streak_buffer_service PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
streak_add_executable(NAME streak-buffer SOURCES main.cpp DEPS streak_buffer_service)
