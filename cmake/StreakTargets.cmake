# SPDX-License-Identifier: Apache-2.0
# Helpers that give every STREAK target the same standard, warnings and architecture flags.

function(streak_target_options target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                           -Wno-sign-conversion)
  # GCC 12's -Wmaybe-uninitialized gives false positives we cannot fix at the source: inside its
  # own avx512fintrin.h (the `__m512 __Y = __Y;` idiom) wherever Eigen kernels are inlined under
  # -march=native, and on std::optional<double> members at -O2/-O3. -Wuninitialized stays on.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(${target} PRIVATE -Wno-maybe-uninitialized)
  endif()
  if(STREAK_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(STREAK_ARCH)
    target_compile_options(${target} PRIVATE -march=${STREAK_ARCH})
    if(STREAK_TUNE)
      target_compile_options(${target} PRIVATE -mtune=${STREAK_TUNE})
    endif()
  endif()
endfunction()

# streak_add_library(NAME <module> SOURCES ... DEPS ...): common/<module> as target streak_<module>,
# public headers under common/<module>/include.
function(streak_add_library)
  cmake_parse_arguments(ARG "" "NAME" "SOURCES;DEPS" ${ARGN})
  add_library(streak_${ARG_NAME} ${ARG_SOURCES})
  target_include_directories(streak_${ARG_NAME} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                                PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(streak_${ARG_NAME} PUBLIC ${ARG_DEPS})
  streak_target_options(streak_${ARG_NAME})
endfunction()

# streak_add_executable(NAME <exe> SOURCES ... DEPS ...)
function(streak_add_executable)
  cmake_parse_arguments(ARG "" "NAME" "SOURCES;DEPS" ${ARGN})
  add_executable(${ARG_NAME} ${ARG_SOURCES})
  target_link_libraries(${ARG_NAME} PRIVATE ${ARG_DEPS})
  streak_target_options(${ARG_NAME})
  if(ARG_NAME MATCHES "^streak-")  # the programs, not the benchmarks
    # A component per program: `cmake --install BUILD --component streak-predict` installs one
    # (tests/integration/systemd installs the five services and their units); no --component
    # installs them all.
    install(TARGETS ${ARG_NAME} RUNTIME DESTINATION bin COMPONENT ${ARG_NAME})
  endif()
endfunction()

# streak_add_gtest(NAME <test> SOURCES ... DEPS ... [LABELS ...]): one executable per suite,
# registered with ctest through gtest_discover_tests. NDEBUG stays undefined so asserts run.
function(streak_add_gtest)
  cmake_parse_arguments(ARG "" "NAME" "SOURCES;DEPS;LABELS" ${ARGN})
  add_executable(${ARG_NAME} ${ARG_SOURCES})
  target_link_libraries(${ARG_NAME} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main)
  target_compile_options(${ARG_NAME} PRIVATE -UNDEBUG)
  target_compile_definitions(${ARG_NAME} PRIVATE
    STREAK_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared")
  streak_target_options(${ARG_NAME})
  include(GoogleTest)
  gtest_discover_tests(${ARG_NAME} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${ARG_LABELS}")
endfunction()

# streak_use_make_certs(<test>): for a test that includes security_fixture.hpp, where the
# project's certificate script and the streak-security it calls are.
function(streak_use_make_certs target)
  add_dependencies(${target} streak-security)
  target_compile_definitions(${target} PRIVATE
    STREAK_MAKE_CERTS="${PROJECT_SOURCE_DIR}/deploy/security/make-certs.sh"
    STREAK_SECURITY_TOOL="$<TARGET_FILE:streak-security>")
endfunction()
