# SPDX-License-Identifier: Apache-2.0
# streak_model: the GTM (fast forward/backward over a flat parameter vector), Adam, the online
# trainer and the checkpoint format. Uses only the header-only vocabulary of common/scene
# (streak/scene/types.hpp), through its include directory, not the scene library.
streak_add_library(NAME model
  SOURCES
    src/adam.cpp
    src/checkpoint.cpp
    src/dynamic_mask.cpp
    src/gtm.cpp
    src/gtm_backward.cpp
    src/gtm_forward.cpp
    src/param_layout.cpp
    src/time_context.cpp
    src/trainer.cpp
  DEPS streak_core Eigen3::Eigen)
target_include_directories(streak_model PUBLIC ${PROJECT_SOURCE_DIR}/common/scene/include)
