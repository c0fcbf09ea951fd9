#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Runs one stage of a settings sweep with streak-experiment: every line of
# tools/experiment/sweeps/STAGE.txt is a variant "name preset [flags...]", run with the stage's
# "# args:" line into OUT/STAGE/name, JOBS at a time. Each variant resumes where it stopped (run
# the same command again after an interruption); at the end `streak-experiment summarize` ranks
# the variants (OUT/STAGE/summary.md).
#   bash tools/experiment/sweep.sh --data ../shared/homer --stage proxy [--out out/sweep]
#        [--jobs 2] [--bin build]
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
data=""
stage=""
out=$root/out/sweep
jobs=2
bin=$root/build
while [ $# -gt 0 ]; do
  case "$1" in
    --data) data=$2; shift 2 ;;
    --stage) stage=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --jobs) jobs=$2; shift 2 ;;
    --bin) bin=$2; shift 2 ;;
    -h|--help) sed -n '3,9p' "$0"; exit 0 ;;
    *) echo "sweep.sh: unknown argument $1" >&2; exit 2 ;;
  esac
done
list=$root/tools/experiment/sweeps/$stage.txt
experiment=$bin/tools/experiment/streak-experiment
[ -n "$data" ] || { echo "sweep.sh: --data DIR is required" >&2; exit 2; }
[ -f "$list" ] || { echo "sweep.sh: no stage '$stage' ($list)" >&2; exit 2; }
[ -x "$experiment" ] || { echo "sweep.sh: $experiment not built" >&2; exit 2; }
read -r -a stage_args <<< "$(sed -n 's/^# args: //p' "$list")"
mkdir -p "$out/$stage"

run_variant() {  # name preset flags...
  local name=$1 preset=$2
  shift 2
  local log=$out/$stage/$name.log
  echo "sweep: $stage/$name started ($(date +%H:%M:%S)), log $log"
  if "$experiment" run --data "$data" --out "$out/$stage/$name" --strategies "$preset" \
      "${stage_args[@]}" "$@" > "$log" 2>&1; then
    echo "sweep: $stage/$name done ($(date +%H:%M:%S))"
  else
    echo "sweep: $stage/$name FAILED, see $log" >&2
  fi
}

running=0
dirs=()
while read -r name preset flags; do
  case "$name" in ''|\#*) continue ;; esac
  dirs+=("$out/$stage/$name")
  # shellcheck disable=SC2086 # flags are words
  run_variant "$name" "$preset" $flags &
  running=$((running + 1))
  if [ "$running" -ge "$jobs" ]; then wait -n; running=$((running - 1)); fi
done < "$list"
wait
"$experiment" summarize "${dirs[@]}" | tee "$out/$stage/summary.md"
