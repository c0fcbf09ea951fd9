#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Graph state -> prediction latency (paced) and throughput (full speed) with bench_latency, one
# table: the predict service inside the bench's process, streak-predict as another process over
# shared memory and over UDP on 127.0.0.1 and, as root with `ip netns`, across two network
# namespaces over UDP (deploy/netns-hosts.sh --latency; --loss P adds a row with P % of the
# packets arriving on predict's namespace dropped). The vocabulary and the states are HOMER's
# (108 nodes) when --data has it, else one synthetic household's; the model a trainer checkpoint
# of that vocabulary (--checkpoint) or a seeded GTM. Prints the machine and the load average:
# figures, never pass/fail. DDS domain D (--domain), D + 1 across the namespaces.
#   bash bench/latency.sh [--bin build] [--data ../shared/homer] [--checkpoint FILE] [--rate 20]
#                         [--states 1000] [--burst 500] [--loss P] [--domain 167]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin=$root/build data=$root/../shared/homer rate=20 states=1000 burst=500 loss=0 domain=167
bench_args=()
while [ $# -gt 0 ]; do
  case "$1" in
    --bin) bin=$2; shift 2 ;;
    --data) data=$2; shift 2 ;;
    --checkpoint) bench_args+=(--checkpoint "$(realpath "$2")"); shift 2 ;;
    --rate) rate=$2; shift 2 ;;
    --states) states=$2; shift 2 ;;
    --burst) burst=$2; shift 2 ;;
    --loss) loss=$2; shift 2 ;;
    --domain) domain=$2; shift 2 ;;
    -h|--help) sed -n '3,12p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "latency.sh: unknown argument $1" >&2; exit 2 ;;
  esac
done
bin=$(cd "$bin" && pwd)
for tool in bench/latency/bench_latency services/predict/streak-predict \
            tools/dataset/streak-dataset; do
  [ -x "$bin/$tool" ] || { echo "latency.sh: $bin/$tool not built" >&2; exit 2; }
done

work=$(mktemp -d)
predict_pid=""
cleanup() {
  if [ -n "$predict_pid" ]; then
    kill "$predict_pid" 2>/dev/null || true
    wait "$predict_pid" || true
  fi
  rm -rf "$work"
}
trap cleanup EXIT
if [ ! -f "$data/union_nodes.csv" ]; then
  data=$work/synthetic
  "$bin/tools/dataset/streak-dataset" synth --out "$data" --households 1 --train-days 2 \
    --test-days 1 >/dev/null
fi
data=$(cd "$data" && pwd)

bench_args+=(--rate "$rate" --states "$states" --burst "$burst")
# bench LOG ARGS...: one row of the table (the bench's log shown if it fails).
bench() {
  local log=$1
  shift
  "$bin/bench/latency/bench_latency" --data "$data" --domain "$domain" "${bench_args[@]}" \
    "$@" >"$log" 2>&1 || { cat "$log" >&2; exit 1; }
  grep '^|' "$log"
}

echo "# graph state -> prediction, $(date -u +%Y-%m-%dT%H:%MZ)"
echo "machine: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), $(nproc) CPUs;" \
  "build: $(grep -m1 'STREAK_ARCH:' "$bin/CMakeCache.txt" | cut -d= -f2 || echo '?');" \
  "data: $data ($(($(wc -l <"$data/union_nodes.csv") - 1)) nodes); ${bench_args[*]};" \
  "load before:" \
  "$(cut -d' ' -f1-3 /proc/loadavg)"
bench "$work/in-process.log" --transport loopback --label "in-process (no transport)"
for transport in shm loopback; do
  "$bin/services/predict/streak-predict" --data "$data" --domain "$domain" \
    --transport "$transport" >"$work/predict-$transport.log" 2>&1 &
  predict_pid=$!
  bench "$work/$transport.log" --transport "$transport" --predict external --no-header \
    --label "$transport, other process"
  kill -TERM "$predict_pid"
  wait "$predict_pid" || { cat "$work/predict-$transport.log" >&2; exit 1; }
  predict_pid=""
done
if [ "$(id -u)" = 0 ] && ip netns list >/dev/null 2>&1; then
  for percent in 0 $([ "$loss" = 0 ] || echo "$loss"); do
    bash "$root/deploy/netns-hosts.sh" --bin "$bin" --latency --data "$data" --loss "$percent" \
      --domain $((domain + 1)) -- "${bench_args[@]}" --no-header
  done
else
  echo "(across network namespaces: skipped, needs root and ip netns)"
fi
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
