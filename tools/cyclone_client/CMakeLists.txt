# SPDX-License-Identifier: Apache-2.0
# streak-cyclone-client: a client of the pipeline on another vendor's DDS (Eclipse Cyclone DDS,
# Debian's cyclonedds-dev), built from the project's own IDL with Cyclone's idlc at build time
# (C, never committed): it reads graph states and predictions, sends a prediction request and
# waits for its answer. Its test runs it against the services in both naming modes
# (tests/integration/interop).
set(cyclone_idl graph prediction)
set(cyclone_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)
file(MAKE_DIRECTORY ${cyclone_dir})
set(cyclone_sources)
foreach(name ${cyclone_idl})
  add_custom_command(
    OUTPUT ${cyclone_dir}/${name}.c ${cyclone_dir}/${name}.h
    COMMAND ${CYCLONE_IDLC} -l c -o ${cyclone_dir} ${PROJECT_SOURCE_DIR}/idl/${name}.idl
    DEPENDS ${PROJECT_SOURCE_DIR}/idl/${name}.idl
    COMMENT "idlc (Cyclone DDS) ${name}.idl"
    VERBATIM)
  list(APPEND cyclone_sources ${cyclone_dir}/${name}.c)
endforeach()
add_library(streak_cyclone_idl STATIC ${cyclone_sources})
target_include_directories(streak_cyclone_idl SYSTEM PUBLIC ${cyclone_dir})
target_link_libraries(streak_cyclone_idl PUBLIC CycloneDDS::ddsc)

streak_add_executable(NAME streak-cyclone-client SOURCES main.cpp cyclone_client.cpp
  DEPS streak_cyclone_idl streak_dds_naming CLI11::CLI11 fmt::fmt)
target_include_directories(streak-cyclone-client PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
