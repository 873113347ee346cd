#!/usr/bin/env bash
# Installs everything vtank needs from Debian 12's apt (idempotent; run as root).
# Set VTANK_NO_CFD=1 to skip the MPI/PETSc stack used by the CFD layers.
set -euo pipefail
packages=(
  build-essential cmake ninja-build ccache git python3
  libeigen3-dev libtomlplusplus-dev libcli11-dev libfmt-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  python3-matplotlib python3-numpy
  clang-format
)
if [[ "${VTANK_NO_CFD:-0}" != 1 ]]; then
  packages+=(libopenmpi-dev openmpi-bin petsc-dev libmetis-dev)
fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  SUDO=""
  [[ $(id -u) -ne 0 ]] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
echo "vtank: dependencies installed"
