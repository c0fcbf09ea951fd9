# SPDX-License-Identifier: Apache-2.0
# The systemd units of deploy/systemd as `cmake --install` ships them, through `systemd-analyze
# verify` and `systemd-analyze security --offline` (no running systemd needed). Installs the
# units and the five services (their install components) into a staging folder; skipped (exit
# 77) without systemd-analyze.
add_test(NAME systemd_units
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/verify_units.sh ${CMAKE_BINARY_DIR})
set_tests_properties(systemd_units PROPERTIES
  LABELS "integration;deploy" SKIP_RETURN_CODE 77 TIMEOUT 300)
# The same units under a real systemd, booted as PID 1 of new namespaces over an overlay of /:
# install.sh --root, the five services secured over shared memory with every hardening option,
# a restart after SIGKILL, no restart after a configuration error, a clean stop. Root with
# CAP_SYS_ADMIN; skipped (exit 77) where namespaces or mounts are not allowed.
add_test(NAME systemd_boot
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/boot_units.sh ${CMAKE_BINARY_DIR} 218)
set_tests_properties(systemd_boot PROPERTIES
  LABELS "integration;deploy" SKIP_RETURN_CODE 77 TIMEOUT 600)
