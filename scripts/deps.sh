#!/usr/bin/env bash
# Installs the Debian 12 packages abrade needs, if any is missing. Needs root (or sudo).
set -euo pipefail
packages=(build-essential cmake pkg-config libeigen3-dev libsundials-dev libhdf5-dev libvtk9-dev
          libsuitesparse-dev libtoml11-dev libcli11-dev nlohmann-json3-dev libgtest-dev libgmock-dev libbenchmark-dev
          python3-matplotlib python3-h5py python3-vtk9 python3-numpy clang libclang-rt-14-dev)
missing=()
for p in "${packages[@]}"; do
  dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "installing: ${missing[*]}"
  sudo=""; [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
