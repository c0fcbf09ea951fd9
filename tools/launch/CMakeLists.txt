# SPDX-License-Identifier: Apache-2.0
# ChildProcess and Supervisor are also what the restart and chaos tests use to start, SIGKILL and
# restart services; the services'
# command lines are a library of their own so that a test reads them without starting anything.
streak_add_library(NAME child_process SOURCES child_process.cpp supervisor.cpp DEPS streak_core)
target_include_directories(streak_child_process PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
streak_add_library(NAME service_args SOURCES service_args.cpp DEPS streak_learn streak_scene)
target_include_directories(streak_service_args PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# The run's online scores per day (table and plot), a library so that a test reads them.
streak_add_library(NAME score_report SOURCES score_report.cpp DEPS streak_eval streak_idl)
target_include_directories(streak_score_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
streak_add_executable(NAME streak-launch SOURCES main.cpp watcher.cpp
  DEPS streak_dds streak_scene streak_learn streak_child_process streak_service_args
       streak_score_report)
