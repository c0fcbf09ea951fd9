# SPDX-License-Identifier: Apache-2.0
# Libraries shared by the services and tools; each module is streak_<module>.
foreach(module core cli scene dds model learn eval store)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
