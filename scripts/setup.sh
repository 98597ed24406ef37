#!/usr/bin/env bash
# Installs the Debian packages tpd builds, tests and plots with. Idempotent: when every package is
# already installed it only checks (about a second) and touches nothing.
set -euo pipefail
packages=(
  build-essential cmake pkg-config
  libsundials-dev libeigen3-dev libboost-dev libhdf5-dev libtomlplusplus-dev
  libcli11-dev nlohmann-json3-dev googletest libgtest-dev libbenchmark-dev libsuitesparse-dev
  libopenmpi-dev openmpi-bin libhypre-dev libhdf5-openmpi-dev
  python3-h5py python3-matplotlib python3-numpy
)
missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi
echo "setup: installing ${missing[*]}"
sudo_cmd=""
[ "$(id -u)" -ne 0 ] && sudo_cmd="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo_cmd apt-get update -qq
$sudo_cmd apt-get install -y -qq --no-install-recommends "${missing[@]}"
