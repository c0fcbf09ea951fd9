#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# cyclone_interop.sh NAMING DOMAIN BUILD_DIR STREAK_LAUNCH STREAK_DATASET CYCLONE_CLIENT CONFIG
# The five services (streak-launch, unsecured, loopback, --naming NAMING) on a tiny synthetic
# dataset, and beside them streak-cyclone-client on Cyclone DDS (CYCLONEDDS_URI=CONFIG, loopback
# only): the client must receive graph states, tick predictions with relocations (each one in
# range: the nested sequence read right) and one answer to its request 4242 (only streak-predict
# writes predictions), and the pipeline must complete with every service stopping cleanly.
set -euo pipefail
naming=$1 domain=$2 build=$3 launch=$4 dataset=$5 client=$6 config=$7
request_id=4242
work=$(mktemp -d)
launch_pid=""
client_pid=""
cleanup() {
  if [ -n "$client_pid" ] && kill -0 "$client_pid" 2>/dev/null; then kill "$client_pid" || true; fi
  if [ -n "$launch_pid" ] && kill -0 "$launch_pid" 2>/dev/null; then
    kill -TERM "$launch_pid" 2>/dev/null || true
    wait "$launch_pid" 2>/dev/null || true
  fi
  rm -rf "$work"
}
trap cleanup EXIT
fail() {
  echo "cyclone_interop ($naming): $*"
  echo "--- streak-cyclone-client"; cat "$work/client.log"
  echo "--- streak-launch"; cat "$work/launch.log"
  exit 1
}
"$dataset" synth --out "$work/data" --households 2 --train-days 2 --test-days 1 --seed 11 >/dev/null
touch "$work/client.log" "$work/launch.log"
# The client first, so that it is there while the predictor runs: the whole tiny pipeline can
# take less time than a late client needs to be discovered.
CYCLONEDDS_URI="file://$config" "$client" --domain "$domain" --naming "$naming" \
  --request-id "$request_id" --after-model 1 --states 10 --predictions 10 --relocations 10 \
  --timeout 240 > "$work/client.log" 2>&1 &
client_pid=$!
for _ in $(seq 600); do  # its endpoints exist (at most 60 s)
  grep -q "cyclone-client: writing" "$work/client.log" && break
  kill -0 "$client_pid" 2>/dev/null || break
  sleep 0.1
done
grep -q "cyclone-client: writing" "$work/client.log" || fail "the client did not start"
"$launch" --bin "$build" --out "$work/out" --data "$work/data" --domain "$domain" \
  --transport loopback --naming "$naming" --insecure --epochs 20 > "$work/launch.log" 2>&1 &
launch_pid=$!
client_rc=0
wait "$client_pid" || client_rc=$?
launch_rc=0
wait "$launch_pid" || launch_rc=$?
launch_pid=""
cat "$work/client.log"
[ "$client_rc" = 0 ] || fail "streak-cyclone-client exited $client_rc"
[ "$launch_rc" = 0 ] || fail "streak-launch exited $launch_rc"
grep -q "pipeline done" "$work/launch.log" || fail "the pipeline did not complete"
# A client that left must not hold a service up at its stop (Cyclone's lease, the config above).
! grep -E "stopped \(exit code [1-9]" "$work/launch.log" || fail "a service did not stop cleanly"
names="streak/graph/state (streak::msg::GraphState)"
[ "$naming" = ros2 ] && names="rt/streak/graph/state (streak_msgs::msg::dds_::GraphState_)"
grep -qF "reading $names" "$work/client.log" || fail "the client did not use the $naming names"
# What the client received: states, tick predictions with relocations, the one answer.
summary=$(grep "cyclone-client: received" "$work/client.log") || fail "no summary line"
states=$(echo "$summary" | sed -E 's/.*received ([0-9]+) graph states.*/\1/')
predictions=$(echo "$summary" | sed -E 's/.*, ([0-9]+) tick predictions.*/\1/')
relocations=$(echo "$summary" | sed -E 's/.* with ([0-9]+) relocations.*/\1/')
[ "$states" -ge 10 ] && [ "$predictions" -ge 10 ] && [ "$relocations" -ge 10 ] ||
  fail "$states states, $predictions predictions with $relocations relocations"
grep -q "cyclone-client: answer to request $request_id: household household" "$work/client.log" ||
  fail "no answer to request $request_id"
echo "$summary" | grep -q ", 1 answer to request $request_id" || fail "not exactly one answer"
echo "cyclone_interop ($naming): ok"
