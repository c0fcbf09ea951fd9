#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The benchmark report: the model benches (training step, forward, 12-step rollout), the learning
# benches, and one whole STREAK session (train, Fisher, curation, evaluation) on household 0 of
# HOMER, or of a synthetic dataset when ../shared/homer is absent. Every figure is printed with
# the load average at the time, because on a shared machine that says whether it can be trusted.
#   bash bench/report.sh [--bin build] [--data DIR] [--epochs 50] [--out out/bench]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin=$root/build
data=$root/../shared/homer
epochs=50
out=$root/out/bench
while [ $# -gt 0 ]; do
  case "$1" in
    --bin) bin=$2; shift 2 ;;
    --data) data=$2; shift 2 ;;
    --epochs) epochs=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    -h|--help) sed -n '3,7p' "$0"; exit 0 ;;
    *) echo "report.sh: unknown argument $1" >&2; exit 2 ;;
  esac
done
for tool in bench/model/bench_model bench/learn/bench_learn tools/experiment/streak-experiment \
            tools/dataset/streak-dataset; do
  [ -x "$bin/$tool" ] || { echo "report.sh: $bin/$tool not built" >&2; exit 2; }
done
mkdir -p "$out"
load() { cut -d' ' -f1-3 /proc/loadavg; }

echo "# STREAK benchmark report, $(date -u +%Y-%m-%dT%H:%MZ)"
echo "machine: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), $(nproc) CPUs;" \
     "build: $(grep -m1 'STREAK_ARCH:' "$bin/CMakeCache.txt" | cut -d= -f2 || echo '?')"
for bench in model/bench_model learn/bench_learn; do
  echo
  echo "## $bench (medians of 5; load before: $(load))"
  "$bin/bench/$bench" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
      2>/dev/null | grep -E '_median|^Benchmark|^-' || true
  echo "load after: $(load)"
done

if [ ! -f "$data/household0/nodes.csv" ]; then
  data=$out/synthetic
  echo
  echo "(no HOMER at the given --data: one synthetic household in $data)"
  "$bin/tools/dataset/streak-dataset" synth --out "$data" --households 1 > /dev/null
fi
session=$out/session-$epochs
rm -rf "$session"
echo
nodes=$(( $(wc -l < "$data/household0/nodes.csv") - 1 ))
echo "## one STREAK session: household 0 of $data ($nodes nodes), $epochs epochs (load before: $(load))"
start=$(date +%s)
"$bin/tools/experiment/streak-experiment" run --data "$data" --households 0 --epochs "$epochs" \
    --strategies streak --no-baselines --out "$session" > "$session.log" 2>&1
wall=$(( $(date +%s) - start ))
results=$session/streak/results.json
number() { grep -o "\"$1\": *[0-9.e+-]*" "$results" | head -1 | sed 's/.*: *//'; }
steps=$(number n_steps)
train=$(number train_seconds)
grep -E 'done: train' "$session.log" | sed 's/^.*\] //'
awk -v s="$steps" -v t="$train" -v w="$wall" \
    'BEGIN { printf "%d steps, %.3f ms per step with the epoch bookkeeping; %d s wall\n", s, 1000 * t / s, w }'
echo "load after: $(load)"
