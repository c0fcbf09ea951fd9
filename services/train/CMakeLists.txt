# SPDX-License-Identifier: Apache-2.0
streak_add_library(NAME train_service SOURCES train_service.cpp train_command_line.cpp
  DEPS streak_dds streak_scene streak_learn streak_model)
target_include_directories(streak_train_service PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
streak_add_executable(NAME streak-train SOURCES main.cpp DEPS streak_train_service)
