# SPDX-License-Identifier: Apache-2.0
# SQLite storage: the RAII wrapper and the buffer service's database (schema in buffer_store.hpp).
streak_add_library(NAME store SOURCES src/sqlite.cpp src/buffer_store.cpp
  DEPS streak_core streak_learn streak_scene SQLite::SQLite3)
