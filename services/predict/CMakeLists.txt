# SPDX-License-Identifier: Apache-2.0
# streak-predict: model snapshots + graph states / requests -> relocation predictions.
streak_add_library(NAME predict_service SOURCES predict_service.cpp predict_command_line.cpp rollout.cpp model_gate.cpp
    online_scoring.cpp
  DEPS streak_dds streak_eval streak_learn streak_scene streak_model streak_store)
target_include_directories(streak_predict_service PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
streak_add_executable(NAME streak-predict SOURCES main.cpp DEPS streak_predict_service)
