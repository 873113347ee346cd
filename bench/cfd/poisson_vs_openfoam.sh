#!/usr/bin/env bash
# Pressure-type Laplace solve on an n³ unit box (default 100³ = 1 M cells): vtank (PETSc CG with
# BoomerAMG / GAMG) against OpenFOAM laplacianFoam (GAMG and PCG/DIC) on the same mesh, the same
# boundary values (T = 0 on xmin/ymin, 1 on xmax/ymax, zero gradient on zmin/zmax), initial guess
# 0 and tolerance 1e-6 on OpenFOAM's normalised residual (relTol 0).
#   bench/cfd/poisson_vs_openfoam.sh [build-dir] [n]
# Needs: apt-get install -y openfoam (laplacianFoam, blockMesh on PATH).
# OpenFOAM time per solve = wall(laplacianFoam, endTime 1) − wall(laplacianFoam, endTime 0)
# (removes mesh reading and start-up); best of two runs each. vtank time = assembly + PETSc
# setup + Krylov of the second (warm) solve, from the bench's own timers.
set -euo pipefail
BUILD=${1:-build}
N=${2:-100}
BENCH="$BUILD/bench/cfd/fv_poisson_bench"
[[ -x "$BENCH" ]] || { echo "build $BENCH first (cmake --build $BUILD --target fv_poisson_bench)"; exit 2; }
command -v laplacianFoam >/dev/null || { echo "laplacianFoam not found (apt-get install -y openfoam)"; exit 2; }
export WM_PROJECT_DIR=$(dpkg -L openfoam | grep -m1 '/etc/controlDict$' | sed 's#/etc/controlDict##')
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
CASE="$WORK/case"
mkdir -p "$CASE/system" "$CASE/constant" "$CASE/0"
header() { printf 'FoamFile { version 2.0; format ascii; class %s; object %s; }\n' "$1" "$2"; }

{ header dictionary blockMeshDict; cat <<EOT
convertToMeters 1;
vertices ((0 0 0) (1 0 0) (1 1 0) (0 1 0) (0 0 1) (1 0 1) (1 1 1) (0 1 1));
blocks (hex (0 1 2 3 4 5 6 7) ($N $N $N) simpleGrading (1 1 1));
edges ();
boundary (
  xmin { type patch; faces ((0 4 7 3)); }
  xmax { type patch; faces ((2 6 5 1)); }
  ymin { type patch; faces ((1 5 4 0)); }
  ymax { type patch; faces ((3 7 6 2)); }
  zmin { type patch; faces ((0 3 2 1)); }
  zmax { type patch; faces ((4 5 6 7)); }
);
mergePatchPairs ();
EOT
} > "$CASE/system/blockMeshDict"

control() { { header dictionary controlDict; cat <<EOT
application laplacianFoam; startFrom startTime; startTime 0; stopAt endTime; endTime $1;
deltaT 1; writeControl timeStep; writeInterval 1000; purgeWrite 0; writeFormat binary;
writePrecision 8; writeCompression off; timeFormat general; timePrecision 6;
runTimeModifiable false;
EOT
} > "$CASE/system/controlDict"; }

{ header dictionary fvSchemes; cat <<EOT
ddtSchemes { default steadyState; }
gradSchemes { default Gauss linear; }
divSchemes { default none; }
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes { default corrected; }
EOT
} > "$CASE/system/fvSchemes"

solution() { { header dictionary fvSolution; cat <<EOT
solvers { T { $1 tolerance 1e-6; relTol 0; maxIter 5000; } }
SIMPLE { nNonOrthogonalCorrectors 0; }
EOT
} > "$CASE/system/fvSolution"; }

{ header dictionary transportProperties; echo 'DT DT [0 2 -1 0 0 0 0] 1;'; } > "$CASE/constant/transportProperties"
{ header volScalarField T; cat <<EOT
dimensions [0 0 0 1 0 0 0];
internalField uniform 0;
boundaryField {
  xmin { type fixedValue; value uniform 0; }
  ymin { type fixedValue; value uniform 0; }
  xmax { type fixedValue; value uniform 1; }
  ymax { type fixedValue; value uniform 1; }
  zmin { type zeroGradient; }
  zmax { type zeroGradient; }
}
EOT
} > "$CASE/0/T"

control 0
solution "solver GAMG; smoother GaussSeidel;"
blockMesh -case "$CASE" > "$WORK/blockMesh.log" 2>&1
grep -m1 "nCells" "$WORK/blockMesh.log" | sed 's/^ */openfoam mesh: /' || true

wall() { local s=$(date +%s.%N); laplacianFoam -case "$CASE" > "$WORK/run.log" 2>&1; local e=$(date +%s.%N); echo "$e - $s" | bc -l; }
best_of_two() { local a=$(wall) b=$(wall); echo "if ($a < $b) $a else $b" | bc -l; }

declare -A OF_TIME OF_ITERS
for method in "GAMG:solver GAMG; smoother GaussSeidel;" "PCG:solver PCG; preconditioner DIC;"; do
  name=${method%%:*}; dict=${method#*:}
  solution "$dict"
  control 0; t0=$(best_of_two)
  control 1; t1=$(best_of_two)
  iters=$(grep -m1 "Solving for T" "$WORK/run.log" | sed 's/.*No Iterations \([0-9]*\).*/\1/')
  final=$(grep -m1 "Solving for T" "$WORK/run.log" | sed 's/.*Final residual = \([^,]*\),.*/\1/')
  OF_TIME[$name]=$(echo "$t1 - $t0" | bc -l); OF_ITERS[$name]=$iters
  printf 'openfoam %-4s: time_per_solve_s %.3f iterations %s final %s (startup %.2f s)\n' \
    "$name" "${OF_TIME[$name]}" "$iters" "$final" "$t0"
done

"$BENCH" "$N" cg+boomeramg cg+gamg cg+bjacobi_ilu | tee "$WORK/vtank.log"
for m in cg+boomeramg cg+gamg cg+bjacobi_ilu; do
  line=$(grep "vtank $m:" "$WORK/vtank.log" | tail -1)
  a=$(echo "$line" | sed 's/.*assembly_s \([0-9.]*\).*/\1/')
  s=$(echo "$line" | sed 's/.*solve_total_s \([0-9.]*\).*/\1/')
  it=$(echo "$line" | sed 's/.*iterations \([0-9]*\).*/\1/')
  t=$(echo "$a + $s" | bc -l)
  printf 'ratio %-13s (%.3f s, %s it) / OpenFOAM GAMG (%.3f s, %s it) = %.2f ; / PCG-DIC (%.3f s, %s it) = %.2f\n' \
    "$m" "$t" "$it" "${OF_TIME[GAMG]}" "${OF_ITERS[GAMG]}" "$(echo "$t / ${OF_TIME[GAMG]}" | bc -l)" \
    "${OF_TIME[PCG]}" "${OF_ITERS[PCG]}" "$(echo "$t / ${OF_TIME[PCG]}" | bc -l)"
done
