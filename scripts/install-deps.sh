#!/usr/bin/env bash
# Installs the Debian 12 packages Crossroads builds and runs with, and nothing else.
# Called by the Makefile when a dependency is missing; safe to run again.
# `install-deps.sh fuzz` also installs clang and libFuzzer, which only `make fuzz` needs.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  sumo sumo-tools
  libproj-dev proj-bin
  libgdal-dev gdal-bin
  libeigen3-dev libfccp-dev libgtest-dev
  libcli11-dev libpugixml-dev nlohmann-json3-dev libssl-dev
  libgsf-1-dev
  libtorch-dev libopenblas0-pthread
  python3 python3-numpy
)
if [ "${1:-}" = fuzz ]; then
  packages+=(clang libclang-rt-14-dev)
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "install-deps: installing ${missing[*]}" >&2
if [ "$(id -u)" -ne 0 ]; then
  SUDO=sudo
else
  SUDO=
fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
