# SPDX-License-Identifier: Apache-2.0
streak_add_library(NAME ingest_service
  SOURCES ingest_service.cpp ingest_live.cpp robot_input_log.cpp ingest_command_line.cpp
  DEPS streak_dds streak_scene streak_store)
target_include_directories(streak_ingest_service PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
streak_add_executable(NAME streak-ingest SOURCES main.cpp DEPS streak_ingest_service)
