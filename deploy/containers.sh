#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The pipeline as containers, for real, with podman and no image registry: makes a local debian:12
# base with mmdebstrap (once), builds deploy/Dockerfile, runs docker-compose.yml with
# podman-compose on synthetic households (or --data DIR), watches the predictions with a
# streak-echo container as any DDS subscriber would, and checks the run: one prediction per
# state tick, each session's test days from that session's model, the final model, samples
# stored = published, and the trainer's checkpoints byte-identical to the offline runner's
# (streak-experiment in the same image) on the same data. Times every stage. Everything it starts
# is removed at the end (containers, network, volumes; the images are kept for the next run).
#
#   deploy/containers.sh [--data DIR] [--households N] [--epochs N] [--arch MARCH] [--domain D]
#                        [--insecure] [--no-build] [--keep DIR]
#     --data DIR      a dataset (e.g. your HOMER download); default: N synthetic households
#     --households N  synthetic households (default 3; 2 train days and 1 test day each)
#     --epochs N      training epochs per session (default 3)
#     --arch MARCH    the image's -march (default: portable, with runtime dispatch)
#     --insecure      run without DDS Security (default: secured, certs made by the certs service)
#     --no-build      use the streak:latest image as it is
#     --keep DIR      keep the logs, the predictions and both runs' checkpoints in DIR
# Needs root (or rootful podman); installs podman, runc, podman-compose and mmdebstrap itself.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)

data="" households=3 epochs=3 arch="" domain=41 insecure=0 build=1 keep=""
while [ $# -gt 0 ]; do
  case $1 in
    --data) data=$(cd "$2" && pwd); shift 2 ;;
    --households) households=$2; shift 2 ;;
    --epochs) epochs=$2; shift 2 ;;
    --arch) arch=$2; shift 2 ;;
    --domain) domain=$2; shift 2 ;;
    --insecure) insecure=1; shift ;;
    --no-build) build=0; shift ;;
    --keep) keep=$2; shift 2 ;;
    -h|--help) sed -n '3,/^set -euo/p' "$0" | sed -n 's/^# \{0,1\}//p'; exit 0 ;;
    *) echo "containers: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done

bash "$root/deploy/install-deps.sh" --containers
export CONTAINERS_CONF=${CONTAINERS_CONF:-$root/deploy/containers/containers.conf}
project=streak-containers-$$
work=$(mktemp -d /tmp/streak-containers.XXXXXX)
chmod 755 "$work"
observer=${project}_observer

compose() {
  local settings=(DATA_DIR="$data" STREAK_EPOCHS="$epochs" STREAK_DOMAIN_ID="$domain")
  [ "$insecure" = 1 ] && settings+=(STREAK_SECURITY=)
  env "${settings[@]}" podman-compose -p "$project" -f "$root/docker-compose.yml" "$@"
}
save_logs() {
  mkdir -p "$work/logs"
  for service in certs ingest graph buffer train predict; do
    podman logs "${project}_${service}_1" >"$work/logs/$service.log" 2>&1 || true
  done
}
cleanup() {
  local code=$?
  podman rm -f "$observer" >/dev/null 2>&1 || true
  save_logs
  compose down -v >/dev/null 2>&1 || true
  # What `down` missed (a container restarting on failure), by the project's label.
  local label=label=io.podman.compose.project=$project
  podman ps -aq --filter "$label" | xargs -r podman rm -f >/dev/null 2>&1 || true
  podman volume ls -q --filter "$label" | xargs -r podman volume rm -f >/dev/null 2>&1 || true
  podman network rm -f "${project}_default" >/dev/null 2>&1 || true
  if [ -n "$keep" ]; then mkdir -p "$keep" && cp -r "$work"/. "$keep"/; fi
  rm -rf "$work"
  exit "$code"
}
trap cleanup EXIT
trap 'exit 130' INT TERM

fail() {
  echo "containers: FAILED: $*" >&2
  save_logs
  for log in "$work"/logs/*.log; do
    [ -s "$log" ] && { echo "--- $log (tail)"; tail -n 15 "$log"; } >&2
  done
  exit 1
}
# await SECONDS WHAT CONDITION...: polls the condition every second.
await() {
  local seconds=$1 what=$2
  shift 2
  local deadline=$((SECONDS + seconds))
  until "$@"; do
    [ $SECONDS -lt $deadline ] || fail "$what not within $seconds s"
    sleep 1
  done
}
log_of() { podman logs "${project}_$1_1" 2>&1; }
log_has() { log_of "$1" | grep -q "$2"; }
lines_of() { podman logs "$1" 2>/dev/null | grep -c '^{' || true; }
stage() { echo "containers: $1 in $(($(date +%s) - $2)) s"; }

started=$(date +%s)
if ! podman image exists debian:12; then
  t=$(date +%s)
  mmdebstrap --variant=apt --quiet bookworm - | podman import - debian:12 >/dev/null
  stage "debian:12 base image made with mmdebstrap" "$t"
fi
if [ "$build" = 1 ]; then
  t=$(date +%s)
  podman build -f "$root/deploy/Dockerfile" --build-arg STREAK_ARCH="$arch" -t streak:latest \
    "$root" >"$work/build.log" 2>&1 || { tail -n 30 "$work/build.log" >&2; fail "podman build"; }
  stage "image streak:latest built (STREAK_ARCH='$arch')" "$t"
fi
image=streak:latest
podman image exists "$image" || fail "no image $image (run without --no-build)"

if [ -z "$data" ]; then
  mkdir -p "$work/data"
  podman run --rm --user 0 -v "$work/data:/out" "$image" streak-dataset synth --out /out \
    --households "$households" --train-days 2 --test-days 1 --seed 7 >/dev/null
  data=$work/data
fi

t=$(date +%s)
# certs on its own first: podman-compose 1.0 starts services in depends_on order but does not wait
# for `service_completed_successfully`. Its second start in `up` changes no file.
compose up -d certs >"$work/up.log" 2>&1 || { cat "$work/up.log" >&2; fail "podman-compose up"; }
podman wait "${project}_certs_1" >/dev/null
[ "$(podman inspect -f '{{.State.ExitCode}}' "${project}_certs_1")" = 0 ] || fail "certs failed"
compose up -d >>"$work/up.log" 2>&1 || { cat "$work/up.log" >&2; fail "podman-compose up"; }

# The observer: any DDS subscriber on the compose network, here with the echo identity (it may
# read every topic and publish none). Predictions are kept for late joiners, so it sees them all.
observer_security=(-e STREAK_SECURITY=)
if [ "$insecure" = 0 ]; then
  observer_security=(-e STREAK_SECURITY=/var/lib/streak/security
    -v "${project}_identity-echo:/var/lib/streak/security:ro")
fi
podman run -d --name "$observer" --network "${project}_default" -e STREAK_DOMAIN_ID="$domain" \
  -e STREAK_TRANSPORT=udp -e STREAK_PEERS=ingest,graph,buffer,train,predict \
  "${observer_security[@]}" "$image" streak-echo streak/predict/relocations >/dev/null

podman wait "${project}_ingest_1" >/dev/null
[ "$(podman inspect -f '{{.State.ExitCode}}' "${project}_ingest_1")" = 0 ] ||
  fail "streak-ingest failed"
sessions=$(log_of ingest | grep -c "ingest: session [0-9]* = " || true)
[ "$sessions" -gt 0 ] || fail "ingest streamed no session"
n_session_lines() { [ "$(log_of graph | grep -c 'graph: .* (session [0-9]*):')" -ge "$sessions" ]; }
await 120 "the graph's $sessions sessions" n_session_lines
ticks=$(log_of graph | awk '/graph: .* \(session [0-9]+\):/ { n += $(NF - 1) } END { print n }')
n_predictions() { [ "$(lines_of "$observer")" -ge "$ticks" ]; }
await 600 "$ticks predictions at the observer" n_predictions
await 120 "model v$sessions" log_has train "model version $sessions published"
await 120 "the memory after the last session" log_has buffer \
  "memory after session $((sessions - 1))"
run_seconds=$(($(date +%s) - t))
restarts=""
for service in ingest graph buffer train predict; do
  n=$(podman inspect -f '{{.RestartCount}}' "${project}_${service}_1")
  [ "$n" = 0 ] || restarts+=" $service $n"
done
[ -z "$restarts" ] || fail "services restarted:$restarts (see their logs)"
podman logs "$observer" 2>/dev/null | grep '^{' >"$work/predictions.jsonl"

# SIGTERM: the graph and the buffer log their totals as they stop.
compose stop >/dev/null 2>&1
published=$(log_of graph | sed -nE 's/.*graph: [0-9]+ households, ([0-9]+) samples published.*/\1/p' |
  awk '{ n += $1 } END { print n + 0 }')
stored=$(log_of buffer | sed -nE 's/.*buffer: ([0-9]+) samples stored.*/\1/p' |
  awk '{ n += $1 } END { print n + 0 }')
python3 "$root/deploy/check-run.py" --name "containers" --predictions "$work/predictions.jsonl" \
  --ticks "$ticks" --households "$sessions" --published "$published" \
  --stored "$stored" --seconds "$run_seconds" || fail "checks"

# The same data through the offline runner in the same image: the pipeline == offline contract.
t=$(date +%s)
mkdir -p "$work/offline" "$work/checkpoints"
podman run --rm --user 0 -v "$data:/data:ro" -v "$work/offline:/out" "$image" \
  streak-experiment run --data /data --out /out --strategies streak --epochs "$epochs" \
  --seeds 1 --no-baselines >"$work/offline.log" 2>&1 || fail "offline runner (see offline.log)"
stage "offline runner" "$t"
podman run --rm --user 0 -v "${project}_checkpoints:/checkpoints:ro" -v "$work/checkpoints:/out" \
  "$image" sh -c 'cp /checkpoints/session_*.ckpt /out/'
for k in $(seq 0 $((sessions - 1))); do
  cmp "$work/checkpoints/session_$k.ckpt" "$work/offline/seed_1/streak/session_$k.ckpt" ||
    fail "session_$k.ckpt differs between the containers and the offline runner"
done
echo "containers: ok: $sessions checkpoints byte-identical to the offline runner;" \
  "$(($(date +%s) - started)) s in all"
