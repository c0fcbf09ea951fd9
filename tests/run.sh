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
# The portable build's runtime dispatch (a native build has nothing to dispatch): the model's
# copies for each x86-64 level, and the test that the loader runs the right one.
cmake -S "$root" -B "$build/portable" -DCMAKE_BUILD_TYPE=Release -DSTREAK_ARCH= \
  -DSTREAK_BUILD_BENCH=OFF -DSTREAK_WERROR=ON >/dev/null
cmake --build "$build/portable" -j"$(nproc)" --target kernel_dispatch_tests kernel_isa_probe
ctest --test-dir "$build/portable" --output-on-failure -R '^KernelDispatch\.'
docker-compose -f "$root/docker-compose.yml" config -q
docker-compose -f "$root/docker-compose.yml" -f "$root/deploy/compose.discovery.yml" config -q
echo "docker-compose.yml (and with deploy/compose.discovery.yml): valid"
