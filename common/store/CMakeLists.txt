# SPDX-License-Identifier: Apache-2.0
# SQLite storage: the RAII wrapper, the checks every service database gets on opening, the buffer
# service's database (schema in buffer_store.hpp) and the predictor's scores (score_store.hpp).
streak_add_library(NAME store
  SOURCES src/sqlite.cpp src/service_database.cpp src/buffer_store.cpp src/score_store.cpp
  DEPS streak_core streak_learn streak_eval streak_scene SQLite::SQLite3)
