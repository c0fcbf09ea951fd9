# SPDX-License-Identifier: Apache-2.0
foreach(area unit numeric integration)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
