# SPDX-License-Identifier: Apache-2.0
# Generates C++ for the topic types with fastddsgen at build time (never committed) into the
# build tree, as library streak_idl.
find_program(FASTDDSGEN fastddsgen REQUIRED)
set(idl_names observation session graph sample model prediction status position score)
set(gen_dir ${CMAKE_CURRENT_BINARY_DIR}/generated/streak/msg)
file(MAKE_DIRECTORY ${gen_dir})

set(gen_sources)
foreach(name ${idl_names})
  set(outputs ${gen_dir}/${name}.cxx ${gen_dir}/${name}.h
              ${gen_dir}/${name}PubSubTypes.cxx ${gen_dir}/${name}PubSubTypes.h)
  add_custom_command(
    OUTPUT ${outputs}
    # -replace: without it fastddsgen silently keeps stale files. No -typeobject: it crashes
    # discovery for sequence<struct> in Fast DDS 2.x (toolchain-notes.md).
    COMMAND ${FASTDDSGEN} -replace -d ${gen_dir} ${CMAKE_CURRENT_SOURCE_DIR}/${name}.idl
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}.idl
    COMMENT "fastddsgen ${name}.idl"
    VERBATIM)
  list(APPEND gen_sources ${gen_dir}/${name}.cxx ${gen_dir}/${name}PubSubTypes.cxx)
endforeach()

add_library(streak_idl ${gen_sources})
target_include_directories(streak_idl SYSTEM PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(streak_idl PUBLIC fastrtps fastcdr)
