# SPDX-License-Identifier: Apache-2.0
streak_add_library(NAME graph_service SOURCES graph_service.cpp graph_command_line.cpp graph_checkpoint.cpp sequencer.cpp
  DEPS streak_dds streak_scene)
target_include_directories(streak_graph_service PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
streak_add_executable(NAME streak-graph SOURCES main.cpp DEPS streak_graph_service)
