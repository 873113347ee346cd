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
bash "$(dirname "$0")/apt-install-missing.sh" "${packages[@]}"
echo "vtank: dependencies installed"
