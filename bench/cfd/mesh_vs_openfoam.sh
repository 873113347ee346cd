#!/usr/bin/env bash
# Mesh generation and reading: vtank (bench/cfd/mesh_bench) against OpenFOAM's blockMesh and
# checkMesh on the same n³ unit box (default 100³ = 1 M hexahedra).
#   bench/cfd/mesh_vs_openfoam.sh [build-dir] [n]
# Needs: apt-get install -y openfoam. OpenFOAM times are wall times of the whole utility (start-up
# included, about 0.1 s); vtank times are best of two in-process. checkMesh does more than
# vtank's quality check (topology, zones, patch topology), read_foam_mesh reads what blockMesh wrote.
set -euo pipefail
BUILD=${1:-build}
N=${2:-100}
BENCH="$BUILD/bench/cfd/mesh_bench"
[[ -x "$BENCH" ]] || { echo "build $BENCH first (cmake --build $BUILD --target mesh_bench)"; exit 2; }
command -v blockMesh >/dev/null || { echo "blockMesh not found (apt-get install -y openfoam)"; exit 2; }
export WM_PROJECT_DIR=$(dpkg -L openfoam | grep -m1 '/etc/controlDict$' | sed 's#/etc/controlDict##')
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
CASE="$WORK/case"
mkdir -p "$CASE/system" "$CASE/constant"
header() { printf 'FoamFile { version 2.0; format ascii; class %s; object %s; }\n' "$1" "$2"; }
{ header dictionary blockMeshDict; cat <<EOT
convertToMeters 1;
vertices ((0 0 0) (1 0 0) (1 1 0) (0 1 0) (0 0 1) (1 0 1) (1 1 1) (0 1 1));
blocks (hex (0 1 2 3 4 5 6 7) ($N $N $N) simpleGrading (1 1 1));
edges ();
boundary ();
defaultPatch { name walls; type wall; }
EOT
} > "$CASE/system/blockMeshDict"
{ header dictionary controlDict; cat <<EOT
application blockMesh; startFrom startTime; startTime 0; stopAt endTime; endTime 1; deltaT 1;
writeControl timeStep; writeInterval 1; writeFormat binary; writePrecision 15; writeCompression off;
timeFormat general; runTimeModifiable false;
EOT
} > "$CASE/system/controlDict"
{ header dictionary fvSchemes; echo 'ddtSchemes {} gradSchemes {} divSchemes {} laplacianSchemes {} interpolationSchemes {} snGradSchemes {}'; } > "$CASE/system/fvSchemes"
{ header dictionary fvSolution; echo 'solvers {}'; } > "$CASE/system/fvSolution"
wall() { local t0 t1; t0=$(date +%s.%N); "$@" > "$WORK/log" 2>&1; t1=$(date +%s.%N); echo "$t1 - $t0" | bc; }
echo "OpenFOAM blockMesh ${N}^3 (binary write) $(wall blockMesh -case "$CASE") s"
echo "OpenFOAM checkMesh ${N}^3 $(wall checkMesh -case "$CASE") s"
grep -q "Mesh OK" "$WORK/log" || { echo "checkMesh failed:"; tail -20 "$WORK/log"; exit 1; }
echo "vtank (best of 2, in-process):"
"$BENCH" "$N" 4 "$CASE"
