#!/usr/bin/env bash
# OpenFOAM v1912 pimpleFoam run of DFG 2D-2 (Re 100) on vtank's dfg_cylinder_2d(LEVEL) cells, for
# the side-by-side comparison in docs/flow-verification.md. by default PISO (1 outer iteration, 2
# correctors, 1 non-orthogonal corrector, momentum predictor), backward (BDF2) in time, central
# (Gauss linear) convection, fixed Δt; C_D, C_L every step from forceCoeffs.
#   examples/14_dfg_2d2/foam_2d2.sh BUILD_DIR CASE_DIR LEVEL DT END_TIME [N_OUTER]
# N_OUTER (default 1 = PISO) > 1 runs PIMPLE with that many outer iterations per step (no
# under-relaxation), the outer-converged scheme that vtank's example uses.
#   python3 examples/14_dfg_2d2/dfg_stats.py CASE_DIR/postProcessing/coeffs/0/coefficient.dat 5
# Needs flow_mesh_export (cmake --build BUILD_DIR --target flow_mesh_export) and OpenFOAM on PATH.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
bench=$here/../../bench/flow
build=$1 case=$2 level=$3 dt=$4 end=$5 outer=${6:-1}
# shellcheck source=../../bench/flow/foam_cases.sh
source "$bench/foam_cases.sh"
mkdir -p "$case/system" "$case/constant" "$case/0"
"$build/bench/flow/flow_mesh_export" dfg "$level" "$case" 0.1 > "$case/log.export"
foam_nu "$case" 1e-03
foam_laminar "$case"
foam_control "$case" pimpleFoam "$end" "$dt" 1000000
foam_dfg_fields "$case" 1.5
{ foam_header dictionary fvSchemes; cat <<EOT
ddtSchemes { default backward; }
gradSchemes { default Gauss linear; }
divSchemes { default none; div(phi,U) Gauss linear; div((nuEff*dev2(T(grad(U))))) Gauss linear; }
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes { default corrected; }
EOT
} > "$case/system/fvSchemes"
{ foam_header dictionary fvSolution; cat <<EOT
solvers {
  p { solver GAMG; smoother GaussSeidel; tolerance 1e-7; relTol 0.01; }
  pFinal { \$p; relTol 0; }
  U { solver smoothSolver; smoother symGaussSeidel; tolerance 1e-8; relTol 0; }
  UFinal { \$U; }
}
PIMPLE { nOuterCorrectors $outer; nCorrectors 2; nNonOrthogonalCorrectors 1; momentumPredictor yes; }
EOT
} > "$case/system/fvSolution"
cat >> "$case/system/controlDict" <<EOT
functions {
  coeffs { type forceCoeffs; libs ("libforces.so"); writeControl timeStep; writeInterval 1;
    patches (cylinder); rho rhoInf; rhoInf 1; CofR (0.2 0.2 0.05); liftDir (0 1 0);
    dragDir (1 0 0); pitchAxis (0 0 1); magUInf 1.0; lRef 0.1; Aref 0.01; }
}
EOT
cd "$case" && /usr/bin/time -v pimpleFoam > log.pimpleFoam 2> time.txt
