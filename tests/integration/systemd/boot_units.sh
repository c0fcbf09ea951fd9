#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The shipped units under a real systemd: boots systemd as PID 1 of new namespaces (mount, PID,
# network with only loopback, UTS, IPC, cgroup) over an overlay of this system's / (nothing of
# the host is written: the overlay's upper layer is a tmpfs), with its own /dev/shm, after
# deploy/systemd/install.sh --root installed the services, the units, the user and the
# identities (make-certs.sh at test time) into it. systemd starts streak.target (the five units
# with every hardening option, DDS Security on, shared memory) on a synthetic dataset streamed
# once, and the test checks what the hardening must not break and what it must do:
# - the pipeline runs through: ingest streams the dataset and exits 0, two sessions are trained,
#   the predictor scores the test days of both households with their session's model;
# - no unit restarted; each runs as streak with no capability, no_new_privs and a seccomp filter;
# - each sees only its own identity in /etc/streak/security and no other service's state;
# - the services exchange data over shared memory (each maps the others' Fast DDS segments);
# - a SIGKILLed predictor is restarted by systemd and continues where it was;
# - a configuration error (exit 2) is not restarted;
# - stopping streak.target stops all five with success and leaves /dev/shm empty;
# - live mode with the shipped streak.env: streak-robot-sim plays the households as the robot,
#   ingest closes a learning session each night, models are trained and days scored.
#   boot_units.sh BUILD_DIR DOMAIN
# Needs root with CAP_SYS_ADMIN (mounts, namespaces) and systemd installed (not running); skipped
# (exit 77) where a container forbids that.
set -euo pipefail
build=${1:?usage: boot_units.sh BUILD_DIR DOMAIN}
domain=${2:?usage: boot_units.sh BUILD_DIR DOMAIN}
repo=$(cd "$(dirname "$0")/../../.." && pwd)
build=$(cd "$build" && pwd)
skip() { echo "boot_units: SKIP: $*"; exit 77; }
fail() { echo "boot_units: FAIL: $*" >&2; exit 1; }
[ "$(id -u)" -eq 0 ] || skip "needs root"
[ -x /lib/systemd/systemd ] || skip "no /lib/systemd/systemd (apt-get install systemd)"
unshare --mount --pid --fork --net --cgroup true 2>/dev/null || skip "no namespaces here"
for exe in tools/dataset/streak-dataset tools/security/streak-security \
  tools/robot_sim/streak-robot-sim; do
  [ -x "$build/$exe" ] || fail "$build/$exe not built"
done

work=$(mktemp -d)
sd_pid=""
cleanup() {
  # PID 1 of the namespace: killing it kills every process in it and drops its mounts.
  if [ -n "$sd_pid" ]; then kill -KILL "$sd_pid" 2>/dev/null || true; fi
  if [ -n "${boot_pid:-}" ]; then wait "$boot_pid" 2>/dev/null || true; fi
  rm -rf "$work"
}
trap cleanup EXIT
"$build/tools/dataset/streak-dataset" synth --out "$work/data" --households 2 --train-days 3 \
  --test-days 1 --seed 7 >/dev/null
bash "$repo/deploy/security/make-certs.sh" --tool "$build/tools/security/streak-security" \
  "$work/certs" >/dev/null

# The booted system: install.sh --root into the overlay, then pivot_root into it and exec systemd
# with streak.target as its default target (so no other service of this system starts).
cat >"$work/boot.sh" <<'BOOT'
set -euo pipefail
work=$1 build=$2 repo=$3 domain=$4
mkdir -p "$work/layer"
mount -t tmpfs -o size=2g tmpfs "$work/layer"
mkdir -p "$work/layer/upper" "$work/layer/ovl" "$work/layer/root"
r=$work/layer/root
mount -t overlay overlay -o "lowerdir=/,upperdir=$work/layer/upper,workdir=$work/layer/ovl" "$r"
mount --rbind /dev "$r/dev"
mount -t tmpfs -o mode=1777 tmpfs "$r/dev/shm"
mount -t proc proc "$r/proc"
mount --rbind /sys "$r/sys"
mount -t tmpfs -o mode=755 tmpfs "$r/run"
mount -t tmpfs -o mode=1777 tmpfs "$r/tmp"
ip link set lo up
bash "$repo/deploy/systemd/install.sh" --build "$build" --root "$r" --certs "$work/certs" \
  >"$work/install.log" 2>&1 || { cat "$work/install.log"; exit 1; }
mkdir -p "$r/srv/streak/data"
cp -a "$work/data/." "$r/srv/streak/data/"
# The robot of the live phase: the simulator and the robot identity (not a service's, so not
# installed by install.sh).
install -m 0755 "$build/tools/robot_sim/streak-robot-sim" "$r/usr/local/bin/"
group=$(awk -F: '$1 == "streak" { print $3 }' "$r/etc/group")
install -d -m 0750 -o 0 -g "$group" "$r/etc/streak/security/robot"
install -m 0640 -o 0 -g "$group" "$work/certs/robot/cert.pem" "$work/certs/robot/key.pem" \
  "$work/certs/robot/permissions.p7s" "$r/etc/streak/security/robot/"
sed -i -e "s/^STREAK_DOMAIN_ID=.*/STREAK_DOMAIN_ID=$domain/" \
  -e 's/^STREAK_INGEST_ARGS=.*/STREAK_INGEST_ARGS="--await-model"/' \
  -e 's/^STREAK_TRAIN_ARGS=.*/STREAK_TRAIN_ARGS="--epochs 2"/' "$r/etc/streak/streak.env"
cd "$r"
mkdir -p oldroot
pivot_root . oldroot
umount -l /oldroot
exec env container=streak-test /lib/systemd/systemd --system --unit=streak.target \
  --show-status=no --log-target=journal
BOOT
unshare --mount --pid --fork --net --uts --ipc --cgroup --propagation private \
  bash "$work/boot.sh" "$work" "$build" "$repo" "$domain" >"$work/boot.log" 2>&1 &
boot_pid=$!
for _ in $(seq 1 120); do
  sd_pid=$(pgrep -P "$boot_pid" -x systemd || true)
  [ -n "$sd_pid" ] && break
  kill -0 "$boot_pid" 2>/dev/null || { cat "$work/boot.log"; fail "the namespace did not boot"; }
  sleep 0.5
done
[ -n "$sd_pid" ] || { cat "$work/boot.log"; fail "no systemd in the namespace after 60 s"; }
in_ns() { nsenter -t "$sd_pid" -m -p -n -u -i -C -r -w "$@"; }
show() { in_ns systemctl show "$1" -p "$2" --value; }
# logged UNIT PATTERN: the unit's journal has a line matching PATTERN. The journal is read whole
# first: `journalctl | grep -q` fails under pipefail when grep stops reading early (SIGPIPE).
logged() {
  local journal
  journal=$(in_ns journalctl -u "$1" -o cat --no-pager 2>/dev/null || true)
  grep -q -- "$2" <<<"$journal"
}
for _ in $(seq 1 120); do
  in_ns systemctl is-system-running >/dev/null 2>&1 && break
  # "starting" or "degraded" exit non-zero too: what matters is that the manager answers.
  [ -n "$(in_ns systemctl is-system-running 2>/dev/null)" ] && break
  sleep 0.5
done
echo "boot_units: systemd $(in_ns systemctl --version | head -1 | cut -d' ' -f2) is PID 1 of" \
  "the namespace (host pid $sd_pid); this system's PID 1 is '$(cat /proc/1/comm)'"

# The dataset streamed once: ingest exits 0, the second session's model reaches the predictor.
roles=(ingest graph buffer train predict)
for _ in $(seq 1 240); do
  [ "$(show streak-ingest.service Result)" = success ] &&
    [ "$(show streak-ingest.service ActiveState)" = inactive ] &&
    logged streak-predict 'score household1 test day 0 model v2' && break
  sleep 1
done
logged streak-predict 'score household1 test day 0 model v2' || {
  in_ns journalctl -u 'streak-*' --no-pager -o short-monotonic | tail -60
  fail "the pipeline did not get through under systemd in 240 s"
}
logged streak-predict 'score household0 test day 0 model v1' ||
  fail "household0's test day was not scored with model v1"
echo "boot_units: ingest streamed the dataset and exited 0; predict scored household0's test day" \
  "with model v1 and household1's with v2"

for role in "${roles[@]}"; do
  unit=streak-$role.service
  [ "$(show "$unit" NRestarts)" = 0 ] || fail "$unit restarted $(show "$unit" NRestarts) times"
done
for role in graph buffer train predict; do
  unit=streak-$role.service
  pid=$(show "$unit" MainPID)
  [ "$pid" -gt 0 ] || fail "$unit is not running"
  status=$(in_ns cat "/proc/$pid/status")
  grep -qE '^Uid:\s+([0-9]+)\s' <<<"$status"
  uid=$(sed -n 's/^Uid:\s*\([0-9]*\).*/\1/p' <<<"$status")
  [ "$(in_ns id -u streak)" = "$uid" ] || fail "$unit runs as uid $uid, not streak"
  grep -qE '^CapEff:\s+0+$' <<<"$status" || fail "$unit has capabilities"
  grep -qE '^NoNewPrivs:\s+1$' <<<"$status" || fail "$unit may gain privileges"
  grep -qE '^Seccomp:\s+2$' <<<"$status" || fail "$unit has no seccomp filter"
  seen=$(in_ns ls "/proc/$pid/root/etc/streak/security" | tr '\n' ' ')
  [ "$seen" = "$(printf '%s\n' ca governance.p7s "$role" | sort | tr '\n' ' ')" ] ||
    fail "$unit sees '$seen' in /etc/streak/security"
  for other in "${roles[@]}"; do
    [ "$other" = "$role" ] && continue
    # InaccessiblePaths= mounts an empty node of mode 0000 over it (root here could still list
    # it, the service's user cannot).
    mode=$(in_ns stat -c %a "/proc/$pid/root/var/lib/streak/$other")
    [ "$mode" = 0 ] && [ -z "$(in_ns ls -A "/proc/$pid/root/var/lib/streak/$other")" ] ||
      fail "$unit sees /var/lib/streak/$other (mode $mode)"
  done
  mapped=$(in_ns grep -c '/dev/shm/fastrtps_' "/proc/$pid/maps" || true)
  [ "$mapped" -gt 2 ] || fail "$unit maps $mapped Fast DDS segments: no shared memory"
done
echo "boot_units: no unit restarted; graph, buffer, train and predict run as streak without" \
  "capabilities, with no_new_privs and seccomp, see only their own identity and state, and map" \
  "each other's Fast DDS shared-memory segments"

# Restart=on-failure: a SIGKILLed predictor comes back and continues after its last answer.
in_ns kill -KILL "$(show streak-predict.service MainPID)"
for _ in $(seq 1 30); do
  [ "$(show streak-predict.service NRestarts)" = 1 ] &&
    [ "$(show streak-predict.service ActiveState)" = active ] && break
  sleep 1
done
[ "$(show streak-predict.service NRestarts)" = 1 ] || fail "the killed predictor was not restarted"
for _ in $(seq 1 30); do
  logged streak-predict 'continuing after it' && break
  sleep 1
done
logged streak-predict 'continuing after it' ||
  fail "the restarted predictor did not continue from its state file"
echo "boot_units: SIGKILLed streak-predict restarted by systemd, continuing after its last state"

# RestartPreventExitStatus=2: a configuration error stays failed.
in_ns sed -i 's/^STREAK_GRAPH_ARGS=.*/STREAK_GRAPH_ARGS="--dt -1"/' /etc/streak/streak.env
in_ns systemctl restart streak-graph.service || true
for _ in $(seq 1 30); do
  [ "$(show streak-graph.service ActiveState)" = failed ] && break
  sleep 1
done
sleep 6  # past RestartSec=5s: a restart, were there one, would have been scheduled by now
[ "$(show streak-graph.service ExecMainStatus)" = 2 ] || fail "graph with --dt -1 did not exit 2"
[ "$(show streak-graph.service ActiveState)" = failed ] &&
  [ "$(show streak-graph.service NRestarts)" = 0 ] || fail "a configuration error was restarted"
echo "boot_units: a configuration error (exit 2) is not restarted: $(in_ns journalctl \
  -u streak-graph -o cat | grep -m1 'must be')"

# Stopping the target stops every service cleanly, and no shared memory is left behind.
in_ns systemctl reset-failed streak-graph.service
in_ns systemctl stop streak.target
for _ in $(seq 1 60); do
  active=0
  for role in "${roles[@]}"; do
    [ "$(show "streak-$role.service" ActiveState)" = inactive ] || active=1
  done
  [ "$active" -eq 0 ] && break
  sleep 1
done
for role in buffer train predict ingest; do
  unit=streak-$role.service
  [ "$(show "$unit" ActiveState)" = inactive ] && [ "$(show "$unit" Result)" = success ] ||
    fail "$unit: $(show "$unit" ActiveState) $(show "$unit" Result) after stop"
done
left=$(in_ns find /dev/shm -mindepth 1 | wc -l)
[ "$left" -eq 0 ] || fail "$left files left in /dev/shm after stop"
echo "boot_units: systemctl stop streak.target: every service inactive with success, /dev/shm empty"

# Live mode as shipped: streak.env from its template (only the domain and the epochs changed),
# streak-robot-sim as the robot (as streak, the robot identity), a learning session each night.
in_ns bash -c 'rm -rf /var/lib/streak/*/* &&
  sed -e "s/^STREAK_DOMAIN_ID=.*/STREAK_DOMAIN_ID=$1/" \
      -e "s/^STREAK_TRAIN_ARGS=.*/STREAK_TRAIN_ARGS=\"--epochs 2\"/" \
      /usr/local/share/streak/streak.env >/etc/streak/streak.env' _ "$domain"
in_ns grep -q '^STREAK_INGEST_ARGS="--live --days-per-session 1"$' /etc/streak/streak.env ||
  fail "the shipped streak.env is not in live mode"
in_ns systemctl start streak.target
in_ns bash -c 'set -a; . /etc/streak/streak.env; set +a; cd /tmp &&
  timeout 300 runuser -u streak -- streak-robot-sim --data /srv/streak/data --days all \
    --realtime 0 --identity robot' >"$work/robot.log" 2>&1 ||
  { tail -20 "$work/robot.log"; fail "streak-robot-sim against the live pipeline failed"; }
for _ in $(seq 1 120); do
  logged streak-train 'model version 7 published' && break
  sleep 1
done
logged streak-train 'model version 7 published' || {
  in_ns journalctl -u 'streak-*' --no-pager -o cat | tail -40
  fail "live mode: no model version 7 (a session per day of 8 days)"
}
predict_log=$(in_ns journalctl -u streak-predict -o cat --no-pager)
n_scored=$(grep -c 'predict: score household' <<<"$predict_log" || true)
[ "$n_scored" -ge 7 ] || fail "live mode: the predictor scored $n_scored days"
[ "$(show streak-ingest.service ActiveState)" = active ] || fail "live ingest is not running"
for role in "${roles[@]}"; do
  [ "$(show "streak-$role.service" NRestarts)" = 0 ] || fail "streak-$role restarted in live mode"
done
echo "boot_units: live mode with the shipped streak.env: $(grep -o '[0-9]* whole days' \
  "$work/robot.log") played by streak-robot-sim, models up to v7 or later, $n_scored days scored"
in_ns systemctl stop streak.target
echo "boot_units: ok"
