# SPDX-License-Identifier: Apache-2.0
# bench_latency: graph state -> prediction latency and throughput through the predict service.
streak_add_executable(NAME bench_latency SOURCES bench_latency.cpp DEPS streak_predict_service)
