# SPDX-License-Identifier: Apache-2.0
# STREAK: continual learning of household object relocations as a Fast DDS microservice pipeline.
cmake_minimum_required(VERSION 3.22)
project(streak VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(STREAK_WERROR "Treat compiler warnings as errors" OFF)
option(STREAK_BUILD_TESTS "Build the GoogleTest suites" ON)
option(STREAK_BUILD_BENCH "Build the Google Benchmark programs" ON)
# libFuzzer targets in tests/fuzz; instruments every target, so a build directory of its own
# (tests/fuzz/run.sh). Clang only.
option(STREAK_FUZZ "Build the libFuzzer targets (clang, ASan, UBSan)" OFF)
# Portable by default (a Docker image may run on another CPU); `native` for benchmarks and
# long experiments on the machine that runs them.
set(STREAK_ARCH "" CACHE STRING "Value for -march= (empty: compiler default, e.g. native)")
# With STREAK_ARCH: -mtune= value. Generic, not -march's own: GCC 12 tunes `-march=native` on a
# Zen 4 for Zen 3 (it has no znver4), and there the training step runs 12 % slower than with
# generic tuning (bench_model, issue 12). Tuning may change which a * b + c GCC fuses (its
# default -ffp-contract=fast), so the last bit of some values: measured on a synthetic run, the
# weights and every count were bitwise the same and the logged EWC penalty moved in digit 16.
set(STREAK_TUNE "generic" CACHE STRING "Value for -mtune= with STREAK_ARCH (empty: -march's own)")
# A portable build still runs the GTM at the CPU's speed: streak_model is then also compiled for
# these x86-64 levels and the dynamic loader picks the best one (common/model/CMakeLists.txt).
set(STREAK_DISPATCH_LEVELS "x86-64-v3;x86-64-v4" CACHE STRING
    "x86-64 levels the portable streak_model is also built for (empty: no runtime dispatch)")
if(STREAK_ARCH OR NOT CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64)$")
  set(STREAK_DISPATCH_LEVELS "")  # one architecture given: nothing to dispatch
endif()
if(STREAK_DISPATCH_LEVELS)
  # Eigen objects cross between portable code and the AVX-512 copy of the model: one alignment
  # (the widest packet's) everywhere, so the layouts and the aligned-load assumptions agree.
  add_compile_definitions(EIGEN_MAX_ALIGN_BYTES=64 EIGEN_MAX_STATIC_ALIGN_BYTES=64)
endif()
set(CMAKE_INSTALL_RPATH "$ORIGIN/../lib")

find_package(fastcdr REQUIRED)
find_package(fastrtps 2.9 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(SQLite3 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(fmt REQUIRED)
find_package(Boost 1.74 REQUIRED)  # header-only: Boost.Math's Student t for the paired tests
find_package(ZLIB REQUIRED)
find_package(Threads REQUIRED)
find_package(OpenSSL REQUIRED)  # DDS Security: certificates checked before Fast DDS uses them
# Another vendor's DDS: the Cyclone DDS client and its interoperability test (Debian's
# cyclonedds-dev and cyclonedds-tools for idlc, installed by deploy/install-deps.sh; the service
# image, built with --build-only, turns it off).
option(STREAK_CYCLONE "Build the Cyclone DDS client (tools/cyclone_client) and its test" ON)
if(STREAK_CYCLONE)
  enable_language(C)  # idlc writes C
  find_package(CycloneDDS 0.10 REQUIRED)
  find_program(CYCLONE_IDLC idlc REQUIRED)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(StreakTargets)
if(STREAK_FUZZ)
  include(StreakFuzz)  # before any target: the libraries under test get its flags too
endif()

if(STREAK_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
endif()

add_subdirectory(idl)
add_subdirectory(common)
add_subdirectory(services)
add_subdirectory(tools)
add_subdirectory(deploy/systemd)  # the units of a robot deployment
if(STREAK_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(STREAK_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(STREAK_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
