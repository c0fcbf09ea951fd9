#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Installs every Debian 12 package STREAK needs to build, test, plot and validate its deployment.
# Idempotent and non-interactive; run as root (or through sudo).
#   install-deps.sh               build, tests, benchmarks, fuzzing, multi-host test, plots
#   install-deps.sh --build-only  only what building the programs needs (the container image)
#   install-deps.sh --containers  the container engine of deploy/containers.sh (podman, runc,
#                                 podman-compose, mmdebstrap)
set -euo pipefail

build_packages=(
  build-essential cmake pkg-config
  libfastrtps-dev libfastcdr-dev fastddsgen
  libeigen3-dev libsqlite3-dev zlib1g-dev
  nlohmann-json3-dev libcli11-dev libspdlog-dev libfmt-dev libboost-dev
  openssl libssl-dev
)
dev_packages=(
  git sqlite3 fastdds-tools
  cyclonedds-dev cyclonedds-tools  # another vendor's DDS: tools/cyclone_client, built with idlc
  libgtest-dev libgmock-dev libbenchmark-dev
  gnuplot-nox docker-compose clang-format
  iproute2 nftables python3 systemd
  clang-14 libfuzzer-14-dev
)
container_packages=(podman runc podman-compose mmdebstrap netavark aardvark-dns iptables uidmap python3)

case "${1:-}" in
  "") packages=("${build_packages[@]}" "${dev_packages[@]}") ;;
  --build-only) packages=("${build_packages[@]}") ;;
  --containers) packages=("${container_packages[@]}") ;;
  -h|--help) sed -n '3,7p' "$0"; exit 0 ;;
  *) echo "install-deps.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
esac

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
echo "install-deps: installing ${missing[*]}"
$SUDO apt-get update -qq
# --no-install-recommends keeps docker-compose from pulling a Docker engine.
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
