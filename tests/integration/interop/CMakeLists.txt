# SPDX-License-Identifier: Apache-2.0
# Another vendor's DDS against the real services: streak-cyclone-client (Cyclone DDS, types from
# the project's IDL by idlc) reads graph states and predictions and gets the answer to its own
# request from streak-launch's five services, in both naming modes (plain and ROS 2 names).
if(NOT STREAK_CYCLONE)
  return()
endif()
set(domain_plain 208)
set(domain_ros2 209)
foreach(naming plain ros2)
  add_test(NAME cyclone_interop_${naming}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cyclone_interop.sh ${naming} ${domain_${naming}}
            ${CMAKE_BINARY_DIR} $<TARGET_FILE:streak-launch> $<TARGET_FILE:streak-dataset>
            $<TARGET_FILE:streak-cyclone-client> ${CMAKE_CURRENT_SOURCE_DIR}/cyclonedds-loopback.xml)
  set_tests_properties(cyclone_interop_${naming} PROPERTIES LABELS integration TIMEOUT 420)
endforeach()
