# SPDX-License-Identifier: Apache-2.0
# The README's topic and QoS tables against the topic table and the QoS profiles of the code.
streak_add_gtest(NAME dds_tests SOURCES readme_tables_test.cpp DEPS streak_dds LABELS unit)
target_compile_definitions(dds_tests PRIVATE STREAK_README="${PROJECT_SOURCE_DIR}/README.md")
