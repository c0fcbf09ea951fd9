# SPDX-License-Identifier: Apache-2.0
# streak_model: the GTM (fast forward/backward over a flat parameter vector), Adam, the online
# trainer and the checkpoint format. Uses only the header-only vocabulary of common/scene
# (streak/scene/types.hpp), through its include directory, not the scene library.
set(model_sources
  src/adam.cpp
  src/checkpoint.cpp
  src/dynamic_mask.cpp
  src/gtm.cpp
  src/gtm_backward.cpp
  src/gtm_forward.cpp
  src/kernel_isa.cpp
  src/param_layout.cpp
  src/time_context.cpp
  src/trainer.cpp)

# One copy of the model compiled for -march=LEVEL (empty: the build's own flags).
function(streak_model_variant target level)
  target_sources(${target} PRIVATE ${model_sources})
  target_include_directories(${target} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                              ${PROJECT_SOURCE_DIR}/common/scene/include
                                       PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(${target} PUBLIC streak_core Eigen3::Eigen)
  streak_target_options(${target})
  if(level)
    target_compile_options(${target} PRIVATE -march=${level})
    target_compile_definitions(${target} PRIVATE STREAK_KERNEL_ISA="${level}")
  elseif(STREAK_ARCH)
    target_compile_definitions(${target} PRIVATE STREAK_KERNEL_ISA="${STREAK_ARCH}")
  else()
    target_compile_definitions(${target} PRIVATE STREAK_KERNEL_ISA="default")
  endif()
endfunction()

if(STREAK_DISPATCH_LEVELS)
  # Runtime dispatch by the dynamic loader (glibc >= 2.33 "glibc-hwcaps"): the same shared library
  # is built once portable (lib/) and once per x86-64 level (lib/glibc-hwcaps/<level>/), all with
  # one SONAME; ld.so loads the best copy the CPU supports. -Bsymbolic-functions binds the
  # library's calls to its own (e.g. AVX-512) Eigen kernels, not to portable copies elsewhere
  # in the process. Only one copy is ever loaded, so no code for an unsupported CPU can run.
  add_library(streak_model SHARED)
  streak_model_variant(streak_model "")
  set_target_properties(streak_model PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
  target_link_options(streak_model PRIVATE -Wl,-Bsymbolic-functions)
  install(TARGETS streak_model LIBRARY DESTINATION lib COMPONENT streak_model)
  foreach(level ${STREAK_DISPATCH_LEVELS})
    set(variant streak_model_${level})
    string(REPLACE "-" "_" variant ${variant})
    add_library(${variant} SHARED)
    streak_model_variant(${variant} ${level})
    set_target_properties(${variant} PROPERTIES
      OUTPUT_NAME streak_model
      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib/glibc-hwcaps/${level})
    target_link_options(${variant} PRIVATE -Wl,-Bsymbolic-functions)
    # Whatever links the model gets every copy built with it.
    add_dependencies(streak_model ${variant})
    install(TARGETS ${variant} LIBRARY DESTINATION lib/glibc-hwcaps/${level}
            COMPONENT streak_model)
  endforeach()
else()
  add_library(streak_model STATIC)
  streak_model_variant(streak_model "")
endif()
