# SPDX-License-Identifier: Apache-2.0
streak_add_gtest(NAME security_unit_tests SOURCES security_documents_test.cpp roles_test.cpp
  DEPS streak_security_documents LABELS unit)
