# SPDX-License-Identifier: Apache-2.0
# DDS Security end to end: certificates made by deploy/security/make-certs.sh at test time.
streak_add_gtest(NAME security_tests SOURCES security_test.cpp
  DEPS streak_test_support LABELS integration)
streak_use_make_certs(security_tests)
