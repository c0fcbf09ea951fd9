# SPDX-License-Identifier: Apache-2.0
streak_add_executable(NAME streak-launch SOURCES main.cpp child_process.cpp watcher.cpp
  DEPS streak_dds streak_scene)
