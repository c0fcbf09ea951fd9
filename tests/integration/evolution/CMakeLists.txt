# SPDX-License-Identifier: Apache-2.0
# Type evolution under Fast DDS 2.9 (README, "Type evolution"): a reader of the current
# GraphState reads a writer whose GraphState has a field appended, and a field appended to a
# struct inside a sequence is not readable by the current type. The next version's C++ comes
# from fastddsgen at build time, like the topic types'.
set(next_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)
file(MAKE_DIRECTORY ${next_dir})
add_custom_command(
  OUTPUT ${next_dir}/next_version.cxx ${next_dir}/next_version.h
         ${next_dir}/next_versionPubSubTypes.cxx ${next_dir}/next_versionPubSubTypes.h
  COMMAND ${FASTDDSGEN} -replace -d ${next_dir} ${CMAKE_CURRENT_SOURCE_DIR}/next_version.idl
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/next_version.idl
  COMMENT "fastddsgen next_version.idl (test)"
  VERBATIM)
add_library(streak_next_version_idl STATIC ${next_dir}/next_version.cxx
                                           ${next_dir}/next_versionPubSubTypes.cxx)
target_include_directories(streak_next_version_idl SYSTEM PUBLIC ${next_dir})
target_link_libraries(streak_next_version_idl PUBLIC fastrtps fastcdr)
streak_add_gtest(NAME type_evolution_tests SOURCES type_evolution_test.cpp
  DEPS streak_next_version_idl streak_test_support LABELS integration)
