#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Installs the STREAK services on a robot (or any host of a pipeline) for systemd: the programs a
# robot runs and their units (`cmake --install`, components below), the `streak` system user
# (sysusers.d) and its state directories (tmpfiles.d), /etc/streak/streak.env (from its template, only when there is none: an edited one
# is kept) and, with --certs, the DDS Security identities into /etc/streak/security; then enables
# streak.target and the roles' units. README: "Running on a robot with systemd".
#   install.sh [--build DIR] [--prefix P] [--certs DIR] [--roles R,...] [--no-enable] [--start]
#              [--root DIR]
# --build DIR    the configured and built build folder (default: build beside deploy/); build
#                the robot's programs with `cmake --build DIR --target streak-ingest ...` (README)
# --prefix P     install prefix (default /usr/local; the units name P/bin/streak-<role>)
# --certs DIR    a security folder of make-certs.sh's layout (DIR/ca/ca.pem, DIR/ca/crl.pem,
#                DIR/governance.p7s, DIR/<identity>/): copies the CA certificate, its revocation
#                list, the governance and the identities of --roles (and `echo`, for watching,
#                when DIR has it) to /etc/streak/security, owned by root, readable by the group
#                streak; never DIR/ca/ca.key. Again after a revocation or a renewal (then restart).
# --roles R,...  the services this host runs (default all five: ingest,graph,buffer,train,predict);
#                only their units are enabled and only their identities copied
# --no-enable    install only; --start also starts streak.target (needs a running systemd)
# --root DIR     install into DIR as the root of another system (an image being built, a test):
#                DESTDIR for cmake, --root for systemd-sysusers and systemctl; nothing is started
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=$(cd "$here/../.." && pwd)/build
prefix=/usr/local
certs=""
roles_list=ingest,graph,buffer,train,predict
enable=1
start=0
root=""
usage() { sed -n '3,24p' "$0" >&2; echo "install.sh: $*" >&2; exit 2; }
die() { echo "install.sh: $*" >&2; exit 1; }
while [ $# -gt 0 ]; do
  case "$1" in
    --build) build=${2:?}; shift 2 ;;
    --prefix) prefix=${2:?}; shift 2 ;;
    --certs) certs=${2:?}; shift 2 ;;
    --roles) roles_list=${2:?}; shift 2 ;;
    --no-enable) enable=0; shift ;;
    --start) start=1; shift ;;
    --root) root=${2:?}; shift 2 ;;
    -h|--help) sed -n '3,24p' "$0"; exit 0 ;;
    *) usage "unknown argument '$1'" ;;
  esac
done
IFS=, read -r -a roles <<<"$roles_list"
for role in "${roles[@]}"; do
  case "$role" in ingest|graph|buffer|train|predict) ;; *) usage "unknown role '$role'" ;; esac
done
[ "$(id -u)" -eq 0 ] || die "run as root (it creates a system user and writes /etc)"
[ -f "$build/CMakeCache.txt" ] || die "$build is no configured build folder (--build DIR)"
[ -z "$root" ] || root=$(mkdir -p "$root" && cd "$root" && pwd)
conf=$root/etc/streak

# The programs a robot runs, their model library and the units, as their install components.
components=(systemd streak_model streak-ingest streak-graph streak-buffer streak-train
            streak-predict streak-echo streak-security)
for component in "${components[@]}"; do
  DESTDIR=$root cmake --install "$build" --prefix "$prefix" --component "$component" >/dev/null ||
    die "cmake --install --component $component failed (is $component built? README)"
done
for role in "${roles[@]}"; do
  [ -x "$root$prefix/bin/streak-$role" ] ||
    die "$prefix/bin/streak-$role was not installed: build it first (cmake --build $build" \
        "--target streak-$role)"
done
echo "install.sh: installed the programs and units under ${root:-}$prefix"

# The user the services run as.
sysusers=""
for file in "$root$prefix/lib/sysusers.d/streak.conf" "$root/etc/sysusers.d/streak.conf"; do
  [ -f "$file" ] && { sysusers=$file; break; }
done
[ -n "$sysusers" ] || die "cmake --install wrote no sysusers.d/streak.conf"
mkdir -p "$root/etc"
if command -v systemd-sysusers >/dev/null; then
  # The file by its path on this system: systemd-sysusers does not put --root before it.
  systemd-sysusers ${root:+--root="$root"} "$sysusers" >/dev/null
elif ! grep -q '^streak:' "$root/etc/passwd" 2>/dev/null; then
  useradd ${root:+--root "$root"} --system --home-dir /var/lib/streak --no-create-home \
    --shell /usr/sbin/nologin streak
fi
grep -q '^streak:' "$root/etc/passwd" || die "no user streak after systemd-sysusers"
# The state directories (tmpfiles.d; systemd-tmpfiles-setup makes them again at every boot).
tmpfiles=${sysusers/sysusers.d/tmpfiles.d}
if command -v systemd-tmpfiles >/dev/null; then
  systemd-tmpfiles --create ${root:+--root="$root"} "$tmpfiles"
else
  for role in ingest graph buffer train predict; do
    install -d -m 0700 -o streak -g streak "$root/var/lib/streak/$role"
  done
fi
# By number: with --root the group is the other system's, which this one may not have.
group=$(awk -F: '$1 == "streak" { print $3 }' "$root/etc/group")
[ -n "$group" ] || die "no group streak in $root/etc/group"

# The environment file: a template, never over the operator's.
install -d -m 0755 "$conf"
if [ -e "$conf/streak.env" ]; then
  echo "install.sh: kept $conf/streak.env; the template is $prefix/share/streak/streak.env" \
    "($(cmp -s "$conf/streak.env" "$root$prefix/share/streak/streak.env" && echo same ||
        echo differs))"
else
  install -m 0644 "$root$prefix/share/streak/streak.env" "$conf/streak.env"
  echo "install.sh: wrote $conf/streak.env (set STREAK_DATA, STREAK_PEERS, the domain there)"
fi

# The identities: what each service needs of make-certs.sh's folder, and never the CA's key.
install -d -m 0750 -o 0 -g "$group" "$conf/security"
if [ -n "$certs" ]; then
  for file in ca/ca.pem ca/crl.pem governance.p7s; do
    [ -f "$certs/$file" ] || die "$certs/$file: missing (make it with deploy/security/make-certs.sh)"
  done
  identities=("${roles[@]}")
  [ -d "$certs/echo" ] && identities+=(echo)
  install -d -m 0750 -o 0 -g "$group" "$conf/security/ca"
  install -m 0640 -o 0 -g "$group" "$certs/ca/ca.pem" "$certs/ca/crl.pem" "$conf/security/ca/"
  install -m 0640 -o 0 -g "$group" "$certs/governance.p7s" "$conf/security/"
  for name in "${identities[@]}"; do
    for file in cert.pem key.pem permissions.p7s; do
      [ -f "$certs/$name/$file" ] || die "$certs/$name/$file: missing (make-certs.sh $certs $name)"
    done
    install -d -m 0750 -o 0 -g "$group" "$conf/security/$name"
    install -m 0640 -o 0 -g "$group" "$certs/$name/cert.pem" "$certs/$name/key.pem" \
      "$certs/$name/permissions.p7s" "$conf/security/$name/"
  done
  echo "install.sh: identities ${identities[*]} in $conf/security (root:streak, keys 0640)"
elif [ ! -f "$conf/security/governance.p7s" ]; then
  echo "install.sh: no identities in $conf/security yet: the services refuse to start secured" \
    "until you run install.sh --certs DIR (or set STREAK_SECURITY= in streak.env: unsecured)"
fi

# Enable the target and this host's roles; reload and start only under a running systemd.
units=(streak.target)
for role in "${roles[@]}"; do units+=("streak-$role.service"); done
running=0
[ -z "$root" ] && [ -d /run/systemd/system ] && running=1
if [ "$running" -eq 1 ]; then
  systemctl daemon-reload
fi
if [ "$enable" -eq 1 ]; then
  systemctl ${root:+--root="$root"} enable "${units[@]}" 2>&1 | sed 's/^/install.sh: /'
fi
if [ "$start" -eq 1 ]; then
  [ "$running" -eq 1 ] || die "--start needs a running systemd (PID 1 is '$(cat /proc/1/comm)')"
  systemctl start streak.target
  systemctl --no-pager status "${units[@]}" | head -40
elif [ "$running" -eq 0 ] && [ -z "$root" ]; then
  echo "install.sh: systemd is not running here (PID 1 is '$(cat /proc/1/comm)'):" \
    "the units start at the next boot under systemd"
fi
