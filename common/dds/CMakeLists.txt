# SPDX-License-Identifier: Apache-2.0
# DDS plumbing every service shares: participant/transport setup, topic table with QoS,
# typed writers and readers, the service inbox, signal handling, the common CLI options and DDS
# Security (identity properties, certificate check, writer roles).
# The wire names of the naming modes are a library of their own, without Fast DDS, so that the
# Cyclone DDS client (tools/cyclone_client) names its topics with the same rules.
streak_add_library(NAME dds_naming SOURCES src/naming.cpp DEPS streak_core)
streak_add_library(NAME dds
  SOURCES src/qos.cpp src/context.cpp src/service_main.cpp src/wire.cpp src/status_reporter.cpp
    src/roles.cpp src/security.cpp src/peer_roles.cpp src/subject_key.cpp
    src/peer_watchdog.cpp src/certificate_check.cpp src/endpoints.cpp
  DEPS streak_core streak_cli streak_dds_naming streak_scene streak_idl fastrtps fastcdr
    CLI11::CLI11 spdlog::spdlog Threads::Threads OpenSSL::Crypto)
