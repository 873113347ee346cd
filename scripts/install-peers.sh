#!/usr/bin/env bash
# Installs the peers the benchmarks in bench/ run side by side (Debian packages only):
# OpenFOAM v1912 with its tutorials, and numpy/scipy for the public Python MMG simulators
# (their source is put on PYTHONPATH, see bench/maneuver/README.md). Idempotent; run as root.
set -euo pipefail
packages=(openfoam openfoam-examples bc python3-numpy python3-scipy hyperfine)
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
echo "vtank: benchmark peers installed"
