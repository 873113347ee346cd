#!/usr/bin/env bash
# OpenFOAM v1912 cases for the flow-solver comparison (sourced by flow_vs_openfoam.sh).
# Every dictionary is written here; settings follow the installed tutorials
# (incompressible/icoFoam/cavity/cavity, incompressible/simpleFoam/pitzDaily), whose pitzDaily
# blockMeshDict is copied and given more cells in z for the 3-D case.
# Needs: apt-get install -y openfoam openfoam-examples.

export WM_PROJECT_DIR=${WM_PROJECT_DIR:-$(dpkg -L openfoam | awk '/\/etc\/controlDict$/ && !f { sub("/etc/controlDict$", ""); print; f = 1 }')}
FOAM_TUTORIALS=${FOAM_TUTORIALS:-$(dpkg -L openfoam-examples | awk '/\/examples\/Allrun$/ && !f { sub("/Allrun$", ""); print; f = 1 }')}

foam_header() { printf 'FoamFile { version 2.0; format ascii; class %s; object %s; }\n' "$1" "$2"; }

# foam_control CASE APP END_TIME DELTA_T WRITE_INTERVAL
foam_control() {
  { foam_header dictionary controlDict; cat <<EOT
application $2; startFrom startTime; startTime 0; stopAt endTime; endTime $3; deltaT $4;
writeControl timeStep; writeInterval $5; purgeWrite 0; writeFormat ascii; writePrecision 12;
writeCompression off; timeFormat general; timePrecision 8; runTimeModifiable false;
EOT
  } > "$1/system/controlDict"
}

# foam_cavity_mesh CASE N SCALE: square cavity [0,1]² × SCALE (tutorial patches).
foam_cavity_mesh() {
  mkdir -p "$1/system" "$1/constant" "$1/0"
  { foam_header dictionary blockMeshDict; cat <<EOT
convertToMeters $3;
vertices ((0 0 0) (1 0 0) (1 1 0) (0 1 0) (0 0 0.1) (1 0 0.1) (1 1 0.1) (0 1 0.1));
blocks (hex (0 1 2 3 4 5 6 7) ($2 $2 1) simpleGrading (1 1 1));
edges ();
boundary (
  movingWall { type wall; faces ((3 7 6 2)); }
  fixedWalls { type wall; faces ((0 4 7 3) (2 6 5 1) (1 5 4 0)); }
  frontAndBack { type empty; faces ((0 3 2 1) (4 5 6 7)); }
);
mergePatchPairs ();
EOT
  } > "$1/system/blockMeshDict"
  { foam_header volVectorField U; cat <<EOT
dimensions [0 1 -1 0 0 0 0]; internalField uniform (0 0 0);
boundaryField {
  movingWall { type fixedValue; value uniform (1 0 0); }
  fixedWalls { type noSlip; }
  frontAndBack { type empty; }
}
EOT
  } > "$1/0/U"
  { foam_header volScalarField p; cat <<EOT
dimensions [0 2 -2 0 0 0 0]; internalField uniform 0;
boundaryField {
  movingWall { type zeroGradient; }
  fixedWalls { type zeroGradient; }
  frontAndBack { type empty; }
}
EOT
  } > "$1/0/p"
}

foam_nu() { { foam_header dictionary transportProperties; echo "transportModel Newtonian; nu $2;"; } > "$1/constant/transportProperties"; }
foam_laminar() { { foam_header dictionary turbulenceProperties; echo "simulationType laminar;"; } > "$1/constant/turbulenceProperties"; }

# icoFoam cavity exactly as the tutorial (lid 1 m/s, side 0.1 m, nu 0.01: Re 10) on N×N cells,
# Δt 2.5e-4, PISO with 2 correctors, NSTEPS steps.
foam_ico_cavity() {
  local case=$1 n=$2 nsteps=$3
  foam_cavity_mesh "$case" "$n" 0.1
  foam_nu "$case" 0.01
  foam_control "$case" icoFoam "$(echo "$nsteps * 0.00025" | bc -l)" 0.00025 1000000
  { foam_header dictionary fvSchemes; cat <<EOT
ddtSchemes { default Euler; }
gradSchemes { default Gauss linear; grad(p) Gauss linear; grad(U) Gauss linear; }
divSchemes { default none; div(phi,U) Gauss linear; }
laplacianSchemes { default Gauss linear orthogonal; }
interpolationSchemes { default linear; }
snGradSchemes { default orthogonal; }
EOT
  } > "$case/system/fvSchemes"
  { foam_header dictionary fvSolution; cat <<EOT
solvers {
  p { solver PCG; preconditioner DIC; tolerance 1e-06; relTol 0.05; }
  pFinal { \$p; relTol 0; }
  U { solver smoothSolver; smoother symGaussSeidel; tolerance 1e-05; relTol 0; }
}
PISO { nCorrectors 2; nNonOrthogonalCorrectors 0; pRefCell 0; pRefValue 0; }
EOT
  } > "$case/system/fvSolution"
}

# simpleFoam laminar steady cavity: unit square, lid 1 m/s, nu = 1/RE, N×N cells; central
# differencing, SIMPLEC (consistent) with U relaxed 0.9; converged when the initial residuals
# of p and U are below TOL (OpenFOAM's normalised residuals).
foam_simple_cavity() {
  local case=$1 n=$2 re=$3 tol=$4
  foam_cavity_mesh "$case" "$n" 1
  foam_nu "$case" "$(awk "BEGIN { print 1 / $re }")"
  foam_laminar "$case"
  foam_control "$case" simpleFoam 50000 1 50000
  { foam_header dictionary fvSchemes; cat <<EOT
ddtSchemes { default steadyState; }
gradSchemes { default Gauss linear; }
divSchemes { default none; div(phi,U) bounded Gauss linear; div((nuEff*dev2(T(grad(U))))) Gauss linear; }
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes { default corrected; }
EOT
  } > "$case/system/fvSchemes"
  { foam_header dictionary fvSolution; cat <<EOT
solvers {
  p { solver GAMG; smoother GaussSeidel; tolerance 1e-10; relTol 0.05; }
  U { solver smoothSolver; smoother symGaussSeidel; tolerance 1e-10; relTol 0.1; }
}
SIMPLE { nNonOrthogonalCorrectors 0; consistent yes; pRefCell 0; pRefValue 0;
  residualControl { p $tol; U $tol; } }
relaxationFactors { equations { U 0.9; } }
EOT
  } > "$case/system/fvSolution"
}

# foam_steady_variant SRC DST ALPHA [P_RELTOL [U_SOLVER]]: a copy of the steady case SRC (mesh
# included) in DST with U relaxed ALPHA and, if given, the p solver's relTol set to P_RELTOL;
# U_SOLVER "bicgstab" replaces the U smoothSolver (symGaussSeidel) by PBiCGStab with DILU, same
# tolerance and relTol.
foam_steady_variant() {
  local src=$1 dst=$2 a=$3 prel=${4:-} usolver=${5:-}
  rm -rf "$dst"; mkdir -p "$dst"
  cp -r "$src/system" "$src/constant" "$src/0" "$dst/"
  sed -i -E "s/equations \{ U [0-9.]+; \}/equations { U $a; }/" "$dst/system/fvSolution"
  [[ -z $prel ]] || sed -i -E "s/^( *p \{ solver GAMG;.* relTol )[0-9.]+;/\1$prel;/" "$dst/system/fvSolution"
  case $usolver in
    "") ;;
    bicgstab) sed -i -E "s/^( *U \{ solver )smoothSolver; smoother symGaussSeidel;/\1PBiCGStab; preconditioner DILU;/" "$dst/system/fvSolution" ;;
    *) echo "foam_steady_variant: unknown U solver '$usolver'" >&2; return 1 ;;
  esac
}

# simpleFoam laminar on the tutorial pitzDaily geometry (step height 25.4 mm, inlet 10 m/s) with
# NZ cells over a depth of DEPTH_MM (NZ = 1, 1 mm: the 2-D tutorial mesh, 12 225 cells; NZ = 80,
# 50 mm: 978 000 hexahedra of about the in-plane size). For NZ > 1 the front and back become
# no-slip walls. nu = 1e-3 m²/s (Re 254 on the inlet height: steady laminar). Tutorial numerics
# (linearUpwind, GAMG, SIMPLEC with U relaxed 0.9).
foam_pitz_laminar() {
  local case=$1 nz=$2 iters=$3 depth=${4:-1} tut="$FOAM_TUTORIALS/incompressible/simpleFoam/pitzDaily"
  local half
  half=$(awk "BEGIN { print $depth / 2 }")
  mkdir -p "$case/system" "$case/constant" "$case/0"
  zcat -f "$tut/system/blockMeshDict"* | sed -E "/^ *hex /{n;s/^( *\([0-9]+ [0-9]+) 1\)$/\1 $nz)/}" |
    sed -E "s/^( *\([-0-9.]+ [-0-9.]+) -0\.5\)$/\1 -$half)/; s/^( *\([-0-9.]+ [-0-9.]+) 0\.5\)$/\1 $half)/" > "$case/system/blockMeshDict"
  local front="type empty;" frontp="type empty;"
  if (( nz > 1 )); then
    sed -i -E '/frontAndBack/,/\}/ s/type +empty;/type wall;/' "$case/system/blockMeshDict"
    front="type noSlip;"; frontp="type zeroGradient;"
  fi
  foam_nu "$case" 1e-03
  foam_laminar "$case"
  foam_control "$case" simpleFoam "$iters" 1 100000
  { foam_header volVectorField U; cat <<EOT
dimensions [0 1 -1 0 0 0 0]; internalField uniform (0 0 0);
boundaryField {
  inlet { type fixedValue; value uniform (10 0 0); }
  outlet { type zeroGradient; }
  upperWall { type noSlip; }
  lowerWall { type noSlip; }
  frontAndBack { $front }
}
EOT
  } > "$case/0/U"
  { foam_header volScalarField p; cat <<EOT
dimensions [0 2 -2 0 0 0 0]; internalField uniform 0;
boundaryField {
  inlet { type zeroGradient; }
  outlet { type fixedValue; value uniform 0; }
  upperWall { type zeroGradient; }
  lowerWall { type zeroGradient; }
  frontAndBack { $frontp }
}
EOT
  } > "$case/0/p"
  { foam_header dictionary fvSchemes; cat <<EOT
ddtSchemes { default steadyState; }
gradSchemes { default Gauss linear; }
divSchemes { default none; div(phi,U) bounded Gauss linearUpwind grad(U); div((nuEff*dev2(T(grad(U))))) Gauss linear; }
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes { default corrected; }
EOT
  } > "$case/system/fvSchemes"
  { foam_header dictionary fvSolution; cat <<EOT
solvers {
  p { solver GAMG; smoother GaussSeidel; tolerance 1e-06; relTol 0.1; }
  U { solver smoothSolver; smoother symGaussSeidel; tolerance 1e-05; relTol 0.1; }
}
SIMPLE { nNonOrthogonalCorrectors 0; consistent yes; residualControl { p 1e-5; U 1e-5; } }
relaxationFactors { equations { U 0.9; } }
EOT
  } > "$case/system/fvSolution"
  { foam_header dictionary decomposeParDict; cat <<EOT
numberOfSubdomains 2; method simple; coeffs { n (2 1 1); }
EOT
  } > "$case/system/decomposeParDict"
}

# Runs a command with each output line prefixed by the wall clock (s since the epoch).
foam_stamped() { "$@" 2>&1 | while IFS= read -r line; do printf '%s %s\n' "$EPOCHREALTIME" "$line"; done; }

# U and p of the DFG channel on vtank's dfg_cylinder_2d cells: parabolic inflow of peak speed
# U_MAX (cell values from dfg_inlet.py), zero-gradient outflow velocity at p = 0, no-slip walls.
#   foam_dfg_fields CASE U_MAX
foam_dfg_fields() {
  local case=$1 inlet
  inlet=$(python3 "$(dirname "${BASH_SOURCE[0]}")/dfg_inlet.py" "$case" "$2")
  { foam_header volVectorField U; cat <<EOT
dimensions [0 1 -1 0 0 0 0]; internalField uniform (0 0 0);
boundaryField {
  inlet { type fixedValue; value $inlet; }
  outlet { type zeroGradient; }
  walls { type noSlip; }
  cylinder { type noSlip; }
  frontAndBack { type empty; }
}
EOT
  } > "$case/0/U"
  { foam_header volScalarField p; cat <<EOT
dimensions [0 2 -2 0 0 0 0]; internalField uniform 0;
boundaryField {
  inlet { type zeroGradient; }
  outlet { type fixedValue; value uniform 0; }
  walls { type zeroGradient; }
  cylinder { type zeroGradient; }
  frontAndBack { type empty; }
}
EOT
  } > "$case/0/p"
}

# simpleFoam laminar DFG 2D-1 (Re 20: Um 0.3 m/s, nu 1e-3) on vtank's dfg_cylinder_2d(LEVEL)
# written by flow_mesh_export (depth 0.1 m); central differencing, SIMPLEC, converged at 1e-8
# residuals; forceCoeffs (C = 2F/(rho Ubar² D depth), Ubar = 0.2) and p at the cylinder's
# front and back points (cellPoint interpolation).
foam_dfg_2d1() {
  local case=$1 level=$2 export_exe=$3
  mkdir -p "$case/system" "$case/constant" "$case/0"
  "$export_exe" dfg "$level" "$case" 0.1 > "$case/log.export"
  foam_nu "$case" 1e-03
  foam_laminar "$case"
  foam_control "$case" simpleFoam 30000 1 30000
  foam_dfg_fields "$case" 0.3
  { foam_header dictionary fvSchemes; cat <<EOT
ddtSchemes { default steadyState; }
gradSchemes { default Gauss linear; }
divSchemes { default none; div(phi,U) bounded Gauss linear; div((nuEff*dev2(T(grad(U))))) Gauss linear; }
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes { default corrected; }
EOT
  } > "$case/system/fvSchemes"
  { foam_header dictionary fvSolution; cat <<EOT
solvers {
  p { solver GAMG; smoother GaussSeidel; tolerance 1e-12; relTol 0.05; }
  U { solver smoothSolver; smoother symGaussSeidel; tolerance 1e-12; relTol 0.1; }
}
SIMPLE { nNonOrthogonalCorrectors 1; consistent yes; residualControl { p 1e-8; U 1e-8; } }
relaxationFactors { equations { U 0.9; } }
EOT
  } > "$case/system/fvSolution"
  cat >> "$case/system/controlDict" <<EOT
functions {
  coeffs { type forceCoeffs; libs ("libforces.so"); writeControl timeStep; writeInterval 1;
    patches (cylinder); rho rhoInf; rhoInf 1; CofR (0.2 0.2 0.05); liftDir (0 1 0);
    dragDir (1 0 0); pitchAxis (0 0 1); magUInf 0.2; lRef 0.1; Aref 0.01; }
  probes { type probes; libs ("libsampling.so"); writeControl timeStep; writeInterval 1;
    fields (p); interpolationScheme cellPoint;
    probeLocations ((0.1499999 0.2 0.05) (0.2500001 0.2 0.05)); }
}
EOT
}
