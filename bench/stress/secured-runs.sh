#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Stress run of the secured main job: N streak-launch runs back to back (secured, embedded
# synthetic households), each with an uncredentialed streak-echo on the same domain, while K busy
# loops keep the cores loaded. After each run it counts, in every service's log, the signs of a
# pair of participants that did not match: a peer whose lease expired, a peer not authenticated
# in time, the authenticated pairs, a wait for readers or a model that timed out, and a stalled
# launcher. One line per run, then the totals; exit 1 if any run failed or timed out.
#   bench/stress/secured-runs.sh [--runs N] [--busy K] [--timeout S] [--domain D]
#                                [--transport shm|loopback|udp] [--out DIR] [--build DIR]
#                                [-- streak-launch options...]
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${STREAK_BUILD_DIR:-$root/build}
runs=10
busy=2
timeout_s=900
domain=61
transport=shm
out=$root/out/stress
extra=()
while [ $# -gt 0 ]; do
  case "$1" in
    --runs) runs=$2; shift 2 ;;
    --busy) busy=$2; shift 2 ;;
    --timeout) timeout_s=$2; shift 2 ;;
    --domain) domain=$2; shift 2 ;;
    --transport) transport=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --build) build=$2; shift 2 ;;
    --) shift; extra=("$@"); break ;;
    -h|--help) sed -n '3,11p' "$0"; exit 0 ;;
    *) echo "secured-runs.sh: unknown argument $1" >&2; exit 2 ;;
  esac
done
launch=$build/tools/launch/streak-launch
echo_tool=$build/tools/echo/streak-echo
for tool in "$launch" "$echo_tool"; do
  [ -x "$tool" ] || { echo "secured-runs.sh: $tool missing (build first)" >&2; exit 1; }
done
mkdir -p "$out"

pids=()
cleanup() { for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done; }
trap cleanup EXIT
for _ in $(seq "$busy"); do (while :; do :; done) & pids+=($!); done

# Patterns of a pair that did not match, as the services and the launcher log them.
signs=("lease expired" "not authenticated for" "stopping, so that a new participant"
       "reader\\(s\\) of .* after" "nothing new for a minute" "restarting")
n_failed=0
summary=$out/summary.txt
: > "$summary"
for run in $(seq "$runs"); do
  dir=$out/run-$run
  rm -rf "$dir"
  mkdir -p "$dir"
  STREAK_SECURITY= "$echo_tool" streak/predict/relocations --domain "$domain" --transport "$transport" \
    > "$dir/uncredentialed-echo.jsonl" 2> "$dir/uncredentialed-echo.log" &
  echo_pid=$!
  pids+=("$echo_pid")
  start=$(date +%s)
  rc=0
  timeout --signal INT --kill-after 30 "$timeout_s" "$launch" --bin "$build" --out "$dir" \
    --domain "$domain" --transport "$transport" "${extra[@]}" > "$dir/launch.out" 2> "$dir/launch.log" || rc=$?
  seconds=$(( $(date +%s) - start ))
  kill "$echo_pid" 2>/dev/null || true
  wait "$echo_pid" 2>/dev/null || true
  counts=""
  for sign in "${signs[@]}"; do
    n=$(cat "$dir"/logs/*.log "$dir/launch.out" "$dir/launch.log" 2>/dev/null | grep -c -E "$sign" || true)
    counts+=" '$sign' $n;"
  done
  # Pairs that authenticated, counted from both ends: 6 participants (5 services and the
  # launcher's watcher) make 15 pairs, 30 "authenticated as" lines of distinct peers.
  n_ends=0
  for log in "$dir"/logs/*.log "$dir/launch.out"; do
    [ -f "$log" ] || continue
    n=$(grep -o "('streak-[a-z-]*') authenticated as" "$log" | sort -u | wc -l)
    n_ends=$((n_ends + n))
  done
  counts+=" authenticated ends $n_ends of 30;"
  load=$(cut -d' ' -f1 /proc/loadavg)
  line="run $run: rc $rc, ${seconds} s, load $load,$counts echo got $(wc -l < "$dir/uncredentialed-echo.jsonl") samples"
  echo "$line" | tee -a "$summary"
  [ "$rc" -eq 0 ] || n_failed=$((n_failed + 1))
done
echo "secured-runs: $((runs - n_failed)) of $runs runs completed" | tee -a "$summary"
[ "$n_failed" -eq 0 ]
