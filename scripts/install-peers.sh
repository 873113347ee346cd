#!/usr/bin/env bash
# Installs the peers the benchmarks in bench/ run side by side (Debian packages only):
# OpenFOAM v1912 with its tutorials, and numpy/scipy for the public Python MMG simulators
# (their source is put on PYTHONPATH, see bench/maneuver/README.md). Idempotent; run as root.
set -euo pipefail
packages=(openfoam openfoam-examples bc python3-numpy python3-scipy hyperfine)
bash "$(dirname "$0")/apt-install-missing.sh" "${packages[@]}"
echo "vtank: benchmark peers installed"
