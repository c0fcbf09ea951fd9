# SPDX-License-Identifier: Apache-2.0
# The command-line convention of every executable: one main wrapper (exit codes 0 ok, 1 failure,
# 2 usage) and the --log-level option.
streak_add_library(NAME cli SOURCES src/run_main.cpp
  DEPS streak_core CLI11::CLI11 spdlog::spdlog)
