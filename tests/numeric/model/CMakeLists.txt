# SPDX-License-Identifier: Apache-2.0
# Numeric tests of streak_model: fast vs reference forward, finite-difference gradients, Adam,
# training determinism and the checkpoint format. One executable, label "numeric".
streak_add_gtest(NAME model_tests
  SOURCES
    adam_test.cpp
    checkpoint_test.cpp
    gtm_forward_test.cpp
    gtm_gradient_test.cpp
    param_layout_test.cpp
    trainer_test.cpp
  DEPS streak_model
  LABELS numeric)
