# SPDX-License-Identifier: Apache-2.0
# streak-dataset: statistics, validation and synthetic generation of STREAK datasets.
streak_add_executable(NAME streak-dataset
  SOURCES main.cpp commands.cpp
  DEPS streak_scene streak_cli CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt)
