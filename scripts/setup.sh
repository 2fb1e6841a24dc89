#!/usr/bin/env bash
# Installs every Debian 12 package plugtherm needs (only the missing ones) and builds it with
# CMake + Ninja in Release into build/. Safe to run again. Needs root for apt-get.
set -euo pipefail
cd "$(dirname "$0")/.."

PACKAGES=(
  build-essential cmake ninja-build pkg-config git
  libeigen3-dev libsqlite3-dev sqlite3 zlib1g-dev
  libfmt-dev libcli11-dev libtomlplusplus-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev libfann-dev
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools
  libncurses-dev gnuplot-nox tmux procps iproute2 nftables iptables libnetfilter-queue-dev
  libmosquitto-dev mosquitto mosquitto-clients openssl
  cyclonedds-dev cyclonedds-tools
  slurm-wlm munge
)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  SUDO=""
  if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
  echo "setup: installing ${missing[*]}"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

BUILD_DIR=${BUILD_DIR:-build}
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release ${CMAKE_ARGS:-}
cmake --build "$BUILD_DIR"
