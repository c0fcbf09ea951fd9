# SPDX-License-Identifier: Apache-2.0
# DDS plumbing every service shares: participant/transport setup, topic table with QoS,
# typed writers and readers, the service inbox, signal handling and the common CLI options.
streak_add_library(NAME dds
  SOURCES src/qos.cpp src/context.cpp src/service_main.cpp src/wire.cpp src/status_reporter.cpp
  DEPS streak_core streak_scene streak_idl fastrtps fastcdr CLI11::CLI11 spdlog::spdlog Threads::Threads)
