# SPDX-License-Identifier: Apache-2.0
# Unit tests of streak_eval: torch-order float32 helpers, the baselines on hand-computed inputs,
# the rollout evaluation on hand-made days, the online scorer against it, and the HOMER household0
# golden counts.
streak_add_gtest(NAME eval_tests
  SOURCES torch_float_test.cpp baselines_test.cpp evaluation_test.cpp first_move_test.cpp
          prequential_scorer_test.cpp golden_test.cpp
  DEPS streak_eval
  LABELS unit)
