# SPDX-License-Identifier: Apache-2.0
# STREAK_FUZZ=ON: every target compiled with libFuzzer's coverage instrumentation, AddressSanitizer
# and UndefinedBehaviorSanitizer, so the fuzzers in tests/fuzz steer by, and stop at, what happens
# inside the libraries they call. UB is fatal (no recover): libFuzzer then saves the input.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "STREAK_FUZZ=ON needs clang (-DCMAKE_CXX_COMPILER=clang++-14), "
                      "not ${CMAKE_CXX_COMPILER_ID}")
endif()
add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                    -fno-omit-frame-pointer -g)
add_link_options(-fsanitize=address,undefined)
