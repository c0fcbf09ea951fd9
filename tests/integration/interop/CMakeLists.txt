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

# Why every IDL type is @final (README, "Type evolution"), from the two code generators and
# Cyclone itself: fastddsgen 2.3 writes the same code for @appendable as for @final, Cyclone's
# idlc makes an @appendable struct delimited (XCDR2), and Cyclone refuses XCDR1 for it.
set(ext_dir ${CMAKE_CURRENT_BINARY_DIR}/extensibility)
set(ext_cyclone_sources)
foreach(ext final appendable)
  set(name ext_${ext})
  file(MAKE_DIRECTORY ${ext_dir}/fastdds_${ext} ${ext_dir}/cyclone)
  set(idl ${CMAKE_CURRENT_SOURCE_DIR}/extensibility/${name}.idl)
  add_custom_command(
    OUTPUT ${ext_dir}/fastdds_${ext}/${name}.cxx ${ext_dir}/fastdds_${ext}/${name}PubSubTypes.cxx
    COMMAND ${FASTDDSGEN} -replace -d ${ext_dir}/fastdds_${ext} ${idl}
    DEPENDS ${idl} COMMENT "fastddsgen ${name}.idl (test)" VERBATIM)
  add_custom_command(
    OUTPUT ${ext_dir}/cyclone/${name}.c ${ext_dir}/cyclone/${name}.h
    COMMAND ${CYCLONE_IDLC} -l c -o ${ext_dir}/cyclone ${idl}
    DEPENDS ${idl} COMMENT "idlc ${name}.idl (test)" VERBATIM)
  list(APPEND ext_cyclone_sources ${ext_dir}/cyclone/${name}.c)
endforeach()
add_library(streak_extensibility_cyclone STATIC ${ext_cyclone_sources})
target_include_directories(streak_extensibility_cyclone SYSTEM PUBLIC ${ext_dir}/cyclone)
target_link_libraries(streak_extensibility_cyclone PUBLIC CycloneDDS::ddsc)
add_custom_target(streak_extensibility_fastdds DEPENDS
  ${ext_dir}/fastdds_final/ext_final.cxx ${ext_dir}/fastdds_appendable/ext_appendable.cxx)
streak_add_gtest(NAME extensibility_tests SOURCES extensibility/extensibility_test.cpp
  DEPS streak_extensibility_cyclone LABELS integration)
add_dependencies(extensibility_tests streak_extensibility_fastdds)
target_compile_definitions(extensibility_tests PRIVATE
  STREAK_EXT_FASTDDS_DIR="${ext_dir}"
  STREAK_EXT_CYCLONE_CONFIG="${CMAKE_CURRENT_SOURCE_DIR}/cyclonedds-loopback.xml")
