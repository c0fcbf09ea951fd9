# SPDX-License-Identifier: Apache-2.0
# Unit tests of streak_dds without a participant: the checks a message from the wire must pass.
streak_add_gtest(NAME wire_tests SOURCES wire_test.cpp DEPS streak_dds GTest::gmock LABELS unit)
