#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# launcher_tiny_dataset.sh BUILD_DIR STREAK_LAUNCH STREAK_DATASET [DOMAIN]
# With STREAK_NAMING=ros2 every participant (launcher, services) goes by the ROS 2 names, and the
# generated permissions must grant those (rt/streak/...), or the secured services cannot start.
set -euo pipefail
build=$1 launch=$2 dataset=$3 domain=${4:-131}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$dataset" synth --out "$work/data" --households 2 --train-days 2 --test-days 1 --seed 11 >/dev/null
"$launch" --bin "$build" --out "$work/out" --data "$work/data" --domain "$domain" --transport loopback \
  --epochs 2 > "$work/launch.log" 2>&1 || { cat "$work/launch.log"; exit 1; }
fail() { echo "launcher_tiny_dataset: $*"; cat "$work/launch.log"; exit 1; }
grep -q "pipeline done" "$work/launch.log" || fail "no completion line"
grep -q "DDS Security on" "$work/launch.log" || fail "not secured by default"
[ -f "$work/out/security/predict/permissions.p7s" ] || fail "no identities made in out/security"
if [ "${STREAK_NAMING:-plain}" = ros2 ]; then
  grep -q "<topic>rt/streak/graph/state</topic>" "$work/out/security/predict/permissions.xml" ||
    fail "the permissions do not grant the ROS 2 topic names"
fi
line=$(grep "pipeline done" "$work/launch.log")
predictions=$(echo "$line" | sed -E 's/.* ([0-9]+) predictions for ([0-9]+) state ticks.*/\1/')
ticks=$(echo "$line" | sed -E 's/.* ([0-9]+) predictions for ([0-9]+) state ticks.*/\2/')
[ "$predictions" = "$ticks" ] && [ "$ticks" -gt 0 ] || fail "$predictions predictions for $ticks ticks"
echo "$line" | grep -q " 0 not by their session's model" || fail "test-day ticks answered by another model"
grep -q "model version 2" "$work/launch.log" || fail "no second model version"
grep -q "## After learning session 1" "$work/launch.log" || fail "no final tables"
grep -q "| household1 |" "$work/launch.log" || fail "no table row of household1"
# The online scores: every day of both households (2 training days and 1 test day each) closed.
grep -q "## Online scores per day" "$work/launch.log" || fail "no online score table"
days=$(grep -cE '^\| (train|test) [0-9]+ \| household[01] \| v' "$work/launch.log" || true)
[ "$days" = 6 ] || fail "$days days scored online, expected 6"
[ -s "$work/out/plots/day_scores.png" ] || fail "no plot of the online scores"
grep -Eq "^ +1 +1 +[0-9]+ +[0-9]+" "$work/launch.log" || fail "no memory row after session 1"
for service in ingest graph buffer train predict; do
  if pgrep -f "$work/out.*streak-$service|streak-$service.*$work" >/dev/null; then
    fail "streak-$service still running"
  fi
done
echo "launcher_tiny_dataset: ok"
