#!/bin/bash
# Iteration error against initial residuals along one vtank steady cavity run (129², SIMPLEC,
# the case file bench/flow/cases/cavity_simple_129.toml):
#     WORK=dir bench/flow/error_history.sh BUILD_DIR [RE...]   (default RE: 100 400)
# For each Re: a tight solution (residuals 1e-10, linear solvers 1e-12) as the limit, then runs
# stopped after N = 40, 80, ..., 400 iterations; prints per N the centreline iteration error
# (iteration_error.py: max |Δu|, |Δv| over the lid speed) next to the initial residuals of u
# and p of iteration N (the tight run's residuals.csv) and their ratios, until the case converges. Runs under nice, one
# at a time; about 2 × 1 800 iterations + 2 tight runs (≈ 1 min CPU per Re on this machine).
# FOAM_CASE=dir (a simpleFoam cavity case of flow_vs_openfoam.sh's WORK, with its converged
# latest time incl. C, and its dir_tight sibling): instead, one simpleFoam run of a copy writing
# every 40 iterations, and the same table from its fields and log (the vtank runs are skipped).
set -euo pipefail
HERE=$(cd "$(dirname "$0")" && pwd)
BUILD=${1:?usage: WORK=dir error_history.sh BUILD_DIR [RE...]}
shift
V="$BUILD/vtank"
C="$HERE/cases/cavity_simple_129.toml"
WORK=${WORK:-$(mktemp -d)}
mkdir -p "$WORK"
if [[ -n ${FOAM_CASE:-} ]]; then
  f="$WORK/foam_history"
  source "$HERE/foam_cases.sh" # WM_PROJECT_DIR for simpleFoam
  rm -rf "$f" && mkdir -p "$f"
  cp -r "$FOAM_CASE/0" "$FOAM_CASE/constant" "$FOAM_CASE/system" "$f/"
  sed -i 's/writeInterval [0-9]*/writeInterval 40/' "$f/system/controlDict"
  nice -n 10 simpleFoam -case "$f" > "$f/log.simpleFoam" 2>&1
  python3 - "$f" "$FOAM_CASE" "$HERE" <<'EOP'
import os, re, shutil, subprocess, sys
f, case, here = sys.argv[1:4]
log = open(os.path.join(f, "log.simpleFoam")).read()
res = {}
for blk in re.split(r"\nTime = ", log)[1:]:
    t = blk.split("\n")[0].strip()
    r = {k: float(v) for k, v in re.findall(r"Solving for (\w+), Initial residual = ([0-9.eE+-]+)", blk)}
    if "p" in r:
        res[t] = (max(v for k, v in r.items() if k.startswith("U")), r["p"])
times = sorted((d for d in os.listdir(case) if re.fullmatch(r"[0-9.]+", d) and d != "0"), key=float)
cc = os.path.join(case, times[-1], "C")
print("# simpleFoam: N max_err r_U r_p max_err/r_U max_err/r_p")
for t in sorted((d for d in os.listdir(f) if re.fullmatch(r"[0-9]+", d) and d != "0"), key=int):
    d = os.path.join(f, "one", t)
    os.makedirs(d, exist_ok=True)
    shutil.copy(os.path.join(f, t, "U"), d)
    shutil.copy(cc, d)
    out = subprocess.run(["python3", os.path.join(here, "iteration_error.py"), "foam",
                          os.path.dirname(d), case + "_tight"], capture_output=True, text=True).stdout
    shutil.rmtree(os.path.dirname(d))
    e = float(out.split()[0].split("=")[1])
    ru, rp = res[t]
    print(f"{t} {e:.3e} {ru:.3e} {rp:.3e} {e / ru:.3g} {e / rp:.3g}")
EOP
  exit 0
fi
res=("$@")
[[ ${#res[@]} -gt 0 ]] || res=(100 400)
for re in "${res[@]}"; do
  nu=$(python3 -c "print(1/$re)")
  t="$WORK/tight$re"
  nice -n 10 "$V" cfd "$C" --set "fluid.nu=$nu" --set solvers.p.tolerance=1e-12 \
    --set solvers.U.tolerance=1e-12 --set solver.max_iterations=20000 \
    --set solver.tolerance=1e-10 -o "$t" > "$t.log" 2>&1
  echo "# Re $re: N max_err r_u r_p max_err/r_u max_err/r_p"
  for n in 40 80 120 160 200 240 280 320 360 400; do
    o="$WORK/n${re}_$n"
    nice -n 10 "$V" cfd "$C" --set "fluid.nu=$nu" --set "solver.max_iterations=$n" \
      -o "$o" > "$o.log" 2>&1
    k=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["iterations"])' "$o/summary.json")
    if [[ $k -lt $n ]]; then echo "# converged (solver.tolerance of the case) after $k iterations"; break; fi
    e=$(python3 "$HERE/iteration_error.py" vtank "$o" "$t")
    python3 - "$t/residuals.csv" "$n" "$e" <<'EOP'
import csv, sys
n, e = int(sys.argv[2]), float(sys.argv[3].split()[0].split("=")[1])
rows = {int(r["iteration"]): r for r in csv.DictReader(open(sys.argv[1]))}
ru, rp = float(rows[n]["residual_u"]), float(rows[n]["residual_p"])
print(f"{n} {e:.3e} {ru:.3e} {rp:.3e} {e / ru:.3g} {e / rp:.3g}")
EOP
  done
done
