#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The README's test command: installs the Debian packages, builds everything with warnings as
# errors, runs every GoogleTest suite through ctest and validates the compose file.
# HOMER tests run when ../shared/homer exists beside the repository and skip otherwise.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${STREAK_BUILD_DIR:-$root/build}

bash "$root/deploy/install-deps.sh"
# Built and run on this machine, so its own instruction set (the Docker image stays portable).
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release \
  -DSTREAK_ARCH="${STREAK_ARCH:-native}" -DSTREAK_WERROR=ON
cmake --build "$build" -j"$(nproc)"
# Fast DDS segments of killed processes (restart tests SIGKILL services) are zombies by then.
trap 'fastdds shm clean >/dev/null 2>&1 || true' EXIT
# Serial: the DDS suites are timing-free but share the two cores with nothing else this way.
# No retries: tests on volatile topics wait until both ends matched (in-process delivery does not
# resend a sample the reader's side had not matched yet).
ctest --test-dir "$build" --output-on-failure --timeout 600
docker-compose -f "$root/docker-compose.yml" config -q
echo "docker-compose.yml: valid"
