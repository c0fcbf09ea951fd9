#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The README's main job: installs the Debian packages, builds, and runs the pipeline's services as
# separate processes over DDS on this host (loopback + shared memory) on the embedded synthetic
# households, or on --data DIR (e.g. ../shared/homer). Every process it starts is stopped at the
# end, and Fast DDS shared-memory leftovers are cleaned. Secured with DDS Security (identities
# made into OUT/security on the first run) unless --insecure. --live runs the robot's loop
# instead: streak-robot-sim plays the households as a robot would, days are cut on its clock,
# every day is predicted and scored online, then learned from (options after --live go to
# streak-launch, e.g. --days-per-session 2 --robot-realtime 5000 --epochs 10).
#   bash deploy/run.sh [--data DIR] [--households household0,...] [--domain N] [--out DIR]
#                      [--insecure] [--live [streak-launch options...]]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${STREAK_BUILD_DIR:-$root/build}
data=""
households=""
domain=${STREAK_DOMAIN_ID:-37}
out=${STREAK_OUT:-$root/out/run}
insecure=""
live=()
while [ $# -gt 0 ]; do
  case "$1" in
    --data) data=$2; shift 2 ;;
    --households) households=$2; shift 2 ;;
    --domain) domain=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --insecure) insecure=--insecure; shift ;;
    --live) live=("$@"); break ;;
    -h|--help) sed -n '2,13p' "$0"; exit 0 ;;
    *) echo "run.sh: unknown argument $1" >&2; exit 2 ;;
  esac
done

bash "$root/deploy/install-deps.sh"
# Built and run on this machine, so its own instruction set (the Docker image stays portable).
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release \
  -DSTREAK_ARCH="${STREAK_ARCH:-native}" >/dev/null
cmake --build "$build" -j"$(nproc)"
exec "$build/tools/launch/streak-launch" --bin "$build" --out "$out" --domain "$domain" \
  ${data:+--data "$data"} ${households:+--households "$households"} $insecure "${live[@]}"
