# SPDX-License-Identifier: Apache-2.0
# streak-security: the governance and permissions documents that deploy/security/make-certs.sh
# signs. The generator lives in library streak_security_documents (used by its tests too).
add_library(streak_security_documents security_documents.cpp)
target_include_directories(streak_security_documents PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(streak_security_documents PUBLIC streak_dds fmt::fmt)
streak_target_options(streak_security_documents)
streak_add_executable(NAME streak-security SOURCES main.cpp DEPS streak_security_documents)
# streak-launch makes its certificates with the script next to the tool in the build tree.
configure_file(${PROJECT_SOURCE_DIR}/deploy/security/make-certs.sh
  ${CMAKE_CURRENT_BINARY_DIR}/make-certs.sh COPYONLY)
