# SPDX-License-Identifier: Apache-2.0
# streak_learn: continual learning over the GTM (algorithm.md section 4): the GTM as an
# evaluation predictor, EWC consolidation, memory-buffer curation with a storage interface,
# deterministic training orders, the session training loop, the three strategies and their
# per-session checkpoints.
streak_add_library(NAME learn
  SOURCES
    src/buffer_quota.cpp
    src/consolidation.cpp
    src/curation.cpp
    src/gtm_predictor.cpp
    src/learner.cpp
    src/memory_store.cpp
    src/replay.cpp
    src/selection.cpp
    src/session_sample.cpp
    src/session_training.cpp
    src/strategy.cpp
    src/strategy_options.cpp
    src/strategy_checkpoint.cpp
    src/training_order.cpp
    src/training_set.cpp
  DEPS streak_model streak_eval streak_scene streak_core Eigen3::Eigen nlohmann_json::nlohmann_json
       fmt::fmt CLI11::CLI11)
