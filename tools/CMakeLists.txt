# SPDX-License-Identifier: Apache-2.0
foreach(tool dataset experiment echo launch security robot_sim)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${tool}/CMakeLists.txt)
    add_subdirectory(${tool})
  endif()
endforeach()
if(STREAK_CYCLONE)
  add_subdirectory(cyclone_client)
endif()
