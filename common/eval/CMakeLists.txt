# SPDX-License-Identifier: Apache-2.0
# streak_eval: the predictor interface, the training-free baselines and the rollout evaluation
# (algorithm.md section 5), offline and online (prequential_scorer.hpp).
streak_add_library(NAME eval
  SOURCES src/predictor.cpp src/torch_float.cpp src/priors.cpp src/baselines.cpp
          src/evaluation.cpp src/first_move.cpp src/prequential_scorer.cpp src/json.cpp
          src/parallel_evaluation.cpp
  DEPS streak_core streak_scene Eigen3::Eigen nlohmann_json::nlohmann_json Threads::Threads)
# The baselines must reproduce torch's float32 results bit for bit: never fuse a * b + c.
target_compile_options(streak_eval PRIVATE -ffp-contract=off)
