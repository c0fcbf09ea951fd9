#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Verifies the systemd units exactly as `cmake --install` ships them (deploy/systemd): installs
# them and the five services into a staging root (DESTDIR, prefix /usr/local as on a robot), adds this host's own unit
# folder to it (sysinit.target, network-online.target, multi-user.target), and runs
#   systemd-analyze verify --root=STAGE streak.target streak-<role>.service ...
# which loads the units from the staging root's unit path and checks every ExecStart= binary under
# it. It fails on any message about our units (a warning is a failure: systemd ignores an unknown
# key and starts the unit without it) and passes over the host's own units. Then: the binaries the
# units name are the ones built, every variable their command lines use is set in streak.env,
# systemd-sysusers creates the streak user from the shipped sysusers.d file, and
# `systemd-analyze security --offline` keeps each unit's exposure at most STREAK_EXPOSURE_MAX.
# Last, two broken copies (an unknown key, a missing binary) must fail the same check, so the
# check itself is seen to catch what it is for.
# Neither verify nor security --offline talks to a running systemd: they read unit files only,
# so the test is the same with PID 1 systemd (a robot) or another PID 1 (a CI container).
#   verify_units.sh BUILD_DIR
# Exit 77 (skipped) without systemd-analyze (Debian's systemd package; install-deps.sh installs it).
set -euo pipefail
build=${1:?usage: verify_units.sh BUILD_DIR}
exposure_max=${STREAK_EXPOSURE_MAX:-1.5}
prefix=/usr/local
roles=(ingest graph buffer train predict)
units=(streak.target)
for role in "${roles[@]}"; do units+=("streak-$role.service"); done

analyze=$(command -v systemd-analyze || true)
if [ -z "$analyze" ]; then
  echo "verify_units: SKIP: no systemd-analyze (apt-get install systemd)"
  exit 77
fi
echo "verify_units: $("$analyze" --version | head -1); PID 1 is '$(cat /proc/1/comm)'" \
  "(verify and security --offline read unit files only, no manager needed)"

stage=$(mktemp -d)
trap 'rm -rf "$stage"' EXIT
fail() { echo "verify_units: FAIL: $*" >&2; exit 1; }

# make_root ROOT: the units and the five services installed under ROOT as `cmake --install`
# installs them (their components: the rest of the build need not be built), beside a copy of
# this host's unit folder.
make_root() {
  local component
  for component in systemd "${roles[@]/#/streak-}"; do
    DESTDIR=$1 cmake --install "$build" --prefix "$prefix" --component "$component" \
      >>"$1.install.log" 2>&1 ||
      { cat "$1.install.log" >&2; fail "cmake --install --component $component into $1 failed"; }
  done
  mkdir -p "$1/usr/lib/systemd" "$1/etc"
  cp -a /usr/lib/systemd/system "$1/usr/lib/systemd/"
}

# check_root ROOT: 0 when systemd-analyze verify says nothing about our units and succeeds.
check_root() {
  local out rc=0
  out=$("$analyze" verify --man=no --root="$1" --recursive-errors=no "${units[@]}" 2>&1) || rc=$?
  local ours host
  ours=$(grep -E 'streak[-.]|streak\.(target|env)' <<<"$out" || true)
  host=$(grep -vE 'streak[-.]|streak\.(target|env)' <<<"$out" || true)
  [ -n "$host" ] && printf '  (host units, not ours, ignored) %s\n' "$host" | head -20
  if [ -n "$ours" ] || [ "$rc" -ne 0 ]; then
    printf '  %s\n' "$ours"
    echo "  systemd-analyze verify exit $rc"
    return 1
  fi
  return 0
}

make_root "$stage/root"
unitdir="$stage/root$prefix/lib/systemd/system"
for unit in "${units[@]}"; do
  [ -f "$unitdir/$unit" ] || fail "cmake --install did not install $prefix/lib/systemd/system/$unit"
done
check_root "$stage/root" || fail "systemd-analyze verify reported our units (above)"
echo "verify_units: systemd-analyze verify --root: ${#units[@]} units clean"

# The binaries the installed units start are the build's, at the install prefix.
for role in "${roles[@]}"; do
  exe=$(sed -n 's/^ExecStart=\([^ ]*\).*/\1/p' "$unitdir/streak-$role.service")
  [ "$exe" = "$prefix/bin/streak-$role" ] || fail "streak-$role.service starts '$exe'"
  built=$(find "$build/services/$role" -maxdepth 1 -name "streak-$role" -type f | head -1)
  [ -n "$built" ] || fail "no built streak-$role in $build/services/$role"
  # By GNU build ID: cmake --install rewrites the run path, so the bytes differ.
  id_built=$(readelf -n "$built" | sed -n 's/.*Build ID: //p')
  id_installed=$(readelf -n "$stage/root$exe" | sed -n 's/.*Build ID: //p')
  [ -n "$id_built" ] && [ "$id_built" = "$id_installed" ] ||
    fail "$exe in the staging root is not the built $built (build id '$id_installed')"
  grep -qE '@[A-Z_]+@' "$unitdir/streak-$role.service" && fail "streak-$role.service: unsubstituted @VAR@"
done
echo "verify_units: ExecStart= of each unit is $prefix/bin/streak-<role>, the built binary" \
  "(same build id)"

# Every variable the command lines expand is set in the shipped streak.env (systemd expands an
# unset one to nothing: `--data` without its value).
env_file="$stage/root$prefix/share/streak/streak.env"
[ -f "$env_file" ] || fail "no $prefix/share/streak/streak.env installed"
vars=$(cat "$unitdir"/streak-*.service | sed -n '/^ExecStart=/,/[^\\]$/p' |
  grep -oE '\$\{?[A-Z_]+\}?' | tr -d '${}' | sort -u)
for var in $vars; do
  grep -qE "^$var=" "$env_file" || fail "the units use \$$var, which streak.env does not set"
done
echo "verify_units: streak.env sets every variable of the command lines: $(echo $vars)"
grep -q "^EnvironmentFile=/etc/streak/streak.env$" "$unitdir/streak-ingest.service" ||
  fail "the units do not read /etc/streak/streak.env"

# The shipped sysusers.d file makes the user the units run as.
if command -v systemd-sysusers >/dev/null; then
  systemd-sysusers --root="$stage/root" >/dev/null 2>&1 || fail "systemd-sysusers --root failed"
  grep -q '^streak:' "$stage/root/etc/passwd" || fail "sysusers.d/streak.conf made no streak user"
  echo "verify_units: systemd-sysusers makes '$(grep '^streak:' "$stage/root/etc/passwd")'"
  # The shipped tmpfiles.d file makes every state directory the units hide from each other.
  systemd-tmpfiles --root="$stage/root" --create >/dev/null 2>&1 ||
    fail "systemd-tmpfiles --root --create failed"
  uid=$(awk -F: '$1 == "streak" { print $3 }' "$stage/root/etc/passwd")
  for role in "${roles[@]}"; do
    dir=$stage/root/var/lib/streak/$role
    [ "$(stat -c '%a %u' "$dir" 2>/dev/null)" = "700 $uid" ] ||
      fail "tmpfiles.d/streak.conf did not make /var/lib/streak/$role 0700 streak"
    grep -q "^InaccessiblePaths=.*%S/streak/$role\b" "$unitdir"/streak-*.service ||
      fail "no unit hides /var/lib/streak/$role"
  done
  echo "verify_units: systemd-tmpfiles makes /var/lib/streak/ROLE (0700 streak) for ${roles[*]}," \
    "each hidden from the other units"
fi

# Exposure of each service unit (0 = fully confined, 10 = unconfined), offline.
for role in "${roles[@]}"; do
  unit="streak-$role.service"
  out=$("$analyze" security --offline=yes --root="$stage/root" --threshold=100 "$unit" 2>&1) ||
    { echo "$out"; fail "systemd-analyze security $unit failed"; }
  score=$(sed -n 's/.*Overall exposure level for [^:]*: \([0-9.]*\).*/\1/p' <<<"$out")
  [ -n "$score" ] || { echo "$out"; fail "no exposure level for $unit"; }
  awk -v s="$score" -v m="$exposure_max" 'BEGIN { exit !(s <= m) }' ||
    { echo "$out"; fail "$unit: exposure $score above $exposure_max"; }
  echo "verify_units: systemd-analyze security $unit: exposure $score (at most $exposure_max)"
done

# The check catches what it is for: an unknown key (systemd would drop the setting with a
# warning) and a unit whose binary is not installed.
make_root "$stage/typo"
sed -i 's/^ProtectSystem=strict/ProtectSistem=strict/' \
  "$stage/typo$prefix/lib/systemd/system/streak-graph.service"
check_root "$stage/typo" >/dev/null 2>&1 && fail "verify passed a unit with an unknown key"
make_root "$stage/nobin"
rm "$stage/nobin$prefix/bin/streak-predict"
check_root "$stage/nobin" >/dev/null 2>&1 && fail "verify passed a unit whose binary is missing"
echo "verify_units: a unit with an unknown key and one without its binary fail the check"
echo "verify_units: ok"
