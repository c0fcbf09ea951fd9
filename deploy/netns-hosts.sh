#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The pipeline spread over three "hosts": network namespaces A, B and C of this machine on a
# bridge (10.77.0.1-3/24, addresses inside the namespaces only, no route out), over UDP only
# (shared memory would cross the namespaces and bypass the network):
#   A 10.77.0.1: streak-ingest, streak-graph (and the Discovery Server)
#   B 10.77.0.2: streak-buffer, streak-train
#   C 10.77.0.3: streak-predict, streak-echo of the graph states and of the predictions
# Run 1 has every process on A with the default transport (shared memory: one host), the
# reference; run 2 discovers by unicast to --peers, run 3 through a Discovery Server
# (--discovery-server); --loss P drops P % of the UDP packets arriving on B and C (nftables) in
# runs 2 and 3. Checks per run: every state tick answered by one prediction, every test-day
# prediction of session k from model version k + 1, the final model version, samples stored =
# samples published; across the runs: the trainer's checkpoints of runs 2 and 3 identical to
# run 1's. Everything made is removed at the end, also on failure or interruption.
# --latency runs instead streak-predict on C and bench_latency (graph states in, predictions
# out) on A, over UDP with --peers, and prints the bench's row; BENCH_ARGS go to bench_latency,
# --data DIR is the dataset of both (default: the synthetic households).
#
# deploy/netns-hosts.sh --bin BUILD_DIR [--loss P] [--epochs N] [--households N] [--domain D]
#                       [--keep DIR]   (DIR: keep the logs, data and checkpoints)
#                       [--latency [--data DIR] [-- BENCH_ARGS...]]
# Needs root (CAP_NET_ADMIN) and `ip netns`; exits 77 (skipped) without them.
set -euo pipefail

bin="" loss=0 epochs=3 households=3 domain=190 keep="" latency=0 latency_data="" bench_args=()
while [ $# -gt 0 ]; do
  case $1 in
    --bin) bin=$2; shift 2 ;;
    --loss) loss=$2; shift 2 ;;
    --epochs) epochs=$2; shift 2 ;;
    --households) households=$2; shift 2 ;;
    --domain) domain=$2; shift 2 ;;
    --keep) keep=$2; shift 2 ;;
    --latency) latency=1; shift ;;
    --data) latency_data=$2; shift 2 ;;
    --) shift; bench_args=("$@"); break ;;
    -h|--help) sed -n '3,/^set -euo/p' "$0" | sed -n 's/^# \{0,1\}//p'; exit 0 ;;
    *) echo "netns-hosts: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
[ -n "$bin" ] || { echo "netns-hosts: --bin BUILD_DIR is required" >&2; exit 2; }
if [ -n "$latency_data" ] && [ "$latency" = 0 ]; then
  echo "netns-hosts: --data needs --latency" >&2
  exit 2
fi
bin=$(cd "$bin" && pwd)

skip() { echo "netns-hosts: skipped: $*"; exit 77; }
[ "$(id -u)" = 0 ] || skip "needs root (CAP_NET_ADMIN) for network namespaces"
command -v ip >/dev/null && ip netns list >/dev/null 2>&1 || skip "'ip netns' is not available"
if [ "$loss" != 0 ] && ! command -v nft >/dev/null; then
  echo "netns-hosts: --loss needs nftables (apt-get install nftables)" >&2
  exit 2
fi

tag=streak$$
ns_a=$tag-a ns_b=$tag-b ns_c=$tag-c ns_hub=$tag-hub
work=$(mktemp -d)
pids=()
cleanup() {
  local code=$?
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do wait "$pid" 2>/dev/null || true; done
  for ns in "$ns_a" "$ns_b" "$ns_c" "$ns_hub"; do ip netns del "$ns" 2>/dev/null || true; done
  if [ -n "$keep" ]; then mkdir -p "$keep" && cp -r "$work"/. "$keep"/; fi
  rm -rf "$work"
  exit "$code"
}
trap cleanup EXIT
trap 'exit 130' INT TERM

fail() {
  echo "netns-hosts: FAILED: $*" >&2
  for log in "$work"/run-*/*.log; do
    [ -f "$log" ] && { echo "--- $log (tail)"; tail -n 15 "$log"; } >&2
  done
  exit 1
}

# The hub namespace holds the bridge, so not even a bridge port is left in the host's namespace.
ip netns add "$ns_hub" || skip "cannot create a network namespace here"
ip -n "$ns_hub" link add br0 type bridge
ip -n "$ns_hub" link set br0 up
address=1
for ns in "$ns_a" "$ns_b" "$ns_c"; do
  ip netns add "$ns"
  ip -n "$ns_hub" link add "port$address" type veth peer name eth0 netns "$ns"
  ip -n "$ns_hub" link set "port$address" master br0 up
  ip -n "$ns" addr add "10.77.0.$address/24" dev eth0
  ip -n "$ns" link set eth0 up
  ip -n "$ns" link set lo up
  address=$((address + 1))
done
if [ "$loss" != 0 ]; then
  for ns in "$ns_b" "$ns_c"; do
    ip netns exec "$ns" nft -f - <<EOF
table inet streak_loss {
  chain input {
    type filter hook input priority 0; policy accept;
    iifname "eth0" meta l4proto udp numgen random mod 100 < $loss counter drop
  }
}
EOF
  done
fi

"$bin/tools/dataset/streak-dataset" synth --out "$work/data" --households "$households" \
  --train-days 2 --test-days 1 --seed 7 >/dev/null

# on NS NAME LOG ARGS...: one process in a namespace, in the background.
on() {
  local ns=$1 log=$2
  shift 2
  ip netns exec "$ns" "$@" >"$log" 2>&1 &
  pids+=($!)
}

# await SECONDS WHAT CONDITION...: polls the condition every 0.2 s.
await() {
  local seconds=$1 what=$2
  shift 2
  local deadline=$((SECONDS + seconds))
  until "$@"; do
    [ $SECONDS -lt $deadline ] || fail "$what not within $seconds s"
    sleep 0.2
  done
}

# has_lines FILE N: FILE has at least N lines (evaluated at every poll of await).
has_lines() { [ -f "$1" ] && [ "$(wc -l <"$1")" -ge "$2" ]; }

# latency: bench_latency on A against streak-predict on C, then exit.
latency() {
  local bench=$bin/bench/latency/bench_latency out=$work/run-latency
  local data=${latency_data:-$work/data}
  [ -x "$bench" ] || fail "$bench not built"
  mkdir -p "$out"
  local dds=(--domain "$domain" --transport udp --peers "10.77.0.1,10.77.0.3")
  local label="udp, across namespaces"
  [ "$loss" = 0 ] || label+=", $loss % loss on predict's host"
  on "$ns_c" "$out/predict.log" "$bin/services/predict/streak-predict" --data "$data" "${dds[@]}"
  ip netns exec "$ns_a" "$bench" --predict external --data "$data" --label "$label" \
    "${dds[@]}" "${bench_args[@]}" >"$out/bench.log" 2>&1 || fail "bench_latency failed"
  grep '^|' "$out/bench.log"
  exit 0
}

# run NAME HOST_A HOST_B HOST_C DDS_ARGS...: the five services and two echoes on the namespaces
# standing for hosts A, B and C, discovering with DDS_ARGS.
run() {
  local name=$1 host_a=$2 host_b=$3 host_c=$4
  shift 4
  local out=$work/run-$name
  mkdir -p "$out"
  local dds=(--domain "$domain" "$@")
  local started=$SECONDS first=${#pids[@]}
  on "$host_b" "$out/buffer.log" "$bin/services/buffer/streak-buffer" --data "$work/data" \
    --db "$out/buffer.db" "${dds[@]}"
  on "$host_b" "$out/train.log" "$bin/services/train/streak-train" --data "$work/data" \
    --checkpoints "$out/checkpoints" --epochs "$epochs" "${dds[@]}"
  ip netns exec "$host_c" "$bin/tools/echo/streak-echo" streak/predict/relocations "${dds[@]}" \
    >"$out/predictions.jsonl" 2>"$out/echo-predictions.log" &
  pids+=($!)
  ip netns exec "$host_c" "$bin/tools/echo/streak-echo" streak/graph/state "${dds[@]}" \
    >"$out/states.jsonl" 2>"$out/echo-states.log" &
  pids+=($!)
  on "$host_c" "$out/predict.log" "$bin/services/predict/streak-predict" --data "$work/data" \
    --await-model --wait-prediction-readers 1 "${dds[@]}"
  on "$host_a" "$out/graph.log" "$bin/services/graph/streak-graph" --data "$work/data" \
    --exit-after-sessions "$households" --wait-state-readers 2 "${dds[@]}"
  local graph_pid=${pids[-1]}
  on "$host_a" "$out/ingest.log" "$bin/services/ingest/streak-ingest" --data "$work/data" \
    --await-model --wait-readers 1 "${dds[@]}"
  wait "${pids[-1]}" || fail "$name: streak-ingest failed"
  wait "$graph_pid" || fail "$name: streak-graph failed"
  local ticks
  ticks=$(awk '/graph: .* ticks$/ { n += $(NF - 1) } END { print n + 0 }' "$out/graph.log")
  [ "$ticks" -gt 0 ] || fail "$name: the graph service reported no ticks"
  await 300 "$name: $ticks predictions" has_lines "$out/predictions.jsonl" "$ticks"
  await 60 "$name: model v$households from the trainer" \
    grep -q "model version $households published" "$out/train.log"
  await 60 "$name: the memory after the last session" \
    grep -q "memory after session $((households - 1))" "$out/buffer.log"
  local run_pids=("${pids[@]:$first}")
  kill -TERM "${run_pids[@]}" 2>/dev/null || true
  for pid in "${run_pids[@]}"; do wait "$pid" 2>/dev/null || true; done
  pids=("${pids[@]:0:$first}")
  local seconds=$((SECONDS - started))

  # Session k is household k (ingest's order): its test days must come from model v(k+1).
  local published stored
  published=$(sed -nE 's/.*graph: [0-9]+ households, ([0-9]+) samples published.*/\1/p' \
    "$out/graph.log" | awk '{ n += $1 } END { print n + 0 }')
  stored=$(sed -nE 's/.*buffer: ([0-9]+) samples stored.*/\1/p' "$out/buffer.log" |
    awk '{ n += $1 } END { print n + 0 }')
  python3 "$(dirname "$0")/check-run.py" --name "netns-hosts: $name" \
    --predictions "$out/predictions.jsonl" --states "$out/states.jsonl" --ticks "$ticks" \
    --households "$households" --published "$published" --stored "$stored" \
    --seconds "$seconds" || fail "$name: checks"
}

[ "$latency" = 0 ] || latency

run single-host "$ns_a" "$ns_a" "$ns_a" --transport default
run peers "$ns_a" "$ns_b" "$ns_c" --transport udp --peers 10.77.0.1,10.77.0.2,10.77.0.3
on "$ns_a" "$work/discovery-server.log" fast-discovery-server -i 0 -l 10.77.0.1 -p 11811
server_pid=${pids[-1]}
run discovery-server "$ns_a" "$ns_b" "$ns_c" --transport udp \
  --discovery-server 10.77.0.1:11811
kill -TERM "$server_pid" 2>/dev/null || true

# Training is deterministic: however the samples travelled, the weights must be the same bits.
n_checkpoints=0
for checkpoint in "$work"/run-single-host/checkpoints/session_*.ckpt; do
  [ -f "$checkpoint" ] || continue
  session=$(basename "$checkpoint")
  for name in peers discovery-server; do
    cmp -s "$checkpoint" "$work/run-$name/checkpoints/$session" ||
      fail "checkpoint $session of the $name run differs from the single-host run's"
  done
  n_checkpoints=$((n_checkpoints + 1))
done
[ "$n_checkpoints" = "$households" ] || fail "$n_checkpoints checkpoints, expected $households"
dropped=""
if [ "$loss" != 0 ]; then
  for ns in "$ns_b" "$ns_c"; do
    dropped+=" $(ip netns exec "$ns" nft list table inet streak_loss |
      sed -nE 's/.*counter packets ([0-9]+) .*/\1/p')"
  done
  dropped=", UDP packets dropped on B and C:$dropped"
fi
echo "netns-hosts: ok ($n_checkpoints checkpoints identical in the three runs; ${loss} % loss" \
  "on B and C$dropped)"
