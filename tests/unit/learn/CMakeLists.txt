# SPDX-License-Identifier: Apache-2.0
# Unit tests of streak_learn and streak-experiment on a tiny synthetic dataset: EWC penalty and
# Fisher, buffer quotas (incl. the paper's Table V), curation ranking and rebuild, training
# orders, strategy determinism and resume, checkpoints, an end-to-end experiment, its
# validation split, its seeds and the report and summary over them.
streak_add_gtest(NAME learn_tests
  SOURCES
    buffer_quota_test.cpp
    consolidation_test.cpp
    curation_test.cpp
    experiment_seeds_test.cpp
    experiment_test.cpp
    learning_options_test.cpp
    selection_test.cpp
    strategy_test.cpp
    training_order_test.cpp
    training_set_test.cpp
    validation_split_test.cpp
  DEPS streak_learn streak_experiment
  LABELS unit)
