# SPDX-License-Identifier: Apache-2.0
# libFuzzer targets (STREAK_FUZZ=ON, cmake/StreakFuzz.cmake): both dataset forms' readers and the
# wire-message validators. tests/fuzz/run.sh builds them in a build directory of their own and runs
# each over its seed corpus in corpus/<name>/.

# streak_add_fuzzer(NAME <name> [SOURCES ...] DEPS ... [INCLUDES ...]): fuzz_<name> from
# <name>_fuzzer.cpp; INCLUDES for the private headers (detail/) of the library a target tests.
add_custom_target(fuzzers)
function(streak_add_fuzzer)
  cmake_parse_arguments(ARG "" "NAME" "SOURCES;DEPS;INCLUDES" ${ARGN})
  set(target fuzz_${ARG_NAME})
  add_executable(${target} ${ARG_NAME}_fuzzer.cpp ${ARG_SOURCES})
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${ARG_INCLUDES})
  target_link_libraries(${target} PRIVATE ${ARG_DEPS})
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  streak_target_options(${target})
  add_dependencies(fuzzers ${target})
endfunction()

set(scene_detail ${PROJECT_SOURCE_DIR}/common/scene/src)
streak_add_fuzzer(NAME event_log DEPS streak_scene)
streak_add_fuzzer(NAME raw_routine DEPS streak_scene INCLUDES ${scene_detail})
streak_add_fuzzer(NAME gz_file DEPS streak_scene INCLUDES ${scene_detail})
# wire.cpp alone rather than all of streak_dds: the validators need only the messages, and the
# rest (participants, security) would triple the instrumented build.
streak_add_fuzzer(NAME wire
  SOURCES ${PROJECT_SOURCE_DIR}/common/dds/src/wire.cpp
  DEPS streak_scene streak_idl
  INCLUDES ${PROJECT_SOURCE_DIR}/common/dds/include)
