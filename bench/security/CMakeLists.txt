# SPDX-License-Identifier: Apache-2.0
# bench_security: what DDS Security costs on this machine (latency and throughput, secured vs not).
streak_add_executable(NAME bench_security SOURCES bench_security.cpp DEPS streak_dds)
