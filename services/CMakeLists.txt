# SPDX-License-Identifier: Apache-2.0
foreach(service ingest graph train buffer predict)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${service}/CMakeLists.txt)
    add_subdirectory(${service})
  endif()
endforeach()
