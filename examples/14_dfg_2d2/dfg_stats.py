#!/usr/bin/env python3
"""St, C_D,max and C_L,max of DFG 2D-2 from a force history, over t >= T_FROM, against the
FEATFLOW reference of data/cfd/ (St = D/(Ū T), T the mean period between up-crossings of the
mean of C_L, linearly interpolated; maxima over the samples, as flow::TimeHistory does).

    dfg_stats.py DIR/forces.csv T_FROM                          # vtank (cylinder_Cx, cylinder_Cy)
    dfg_stats.py CASE/postProcessing/coeffs/0/coefficient.dat T_FROM   # OpenFOAM forceCoeffs
"""
import csv
import sys

ST, CD_MAX, CL_MAX = 0.30184, 3.22739, 0.98658


def history(path):
    t, cd, cl = [], [], []
    if path.endswith(".csv"):
        for row in csv.DictReader(open(path)):
            t.append(float(row["time"]))
            cd.append(float(row["cylinder_Cx"]))
            cl.append(float(row["cylinder_Cy"]))
    else:  # OpenFOAM coefficient.dat: Time Cd Cs Cl ...
        for line in open(path):
            v = line.split()
            if line.startswith("#") or len(v) < 4:
                continue
            t.append(float(v[0]))
            cd.append(float(v[1]))
            cl.append(float(v[3]))
    return t, cd, cl


def main():
    t, cd, cl = history(sys.argv[1])
    t_from = float(sys.argv[2]) if len(sys.argv) > 2 else 4.0
    keep = [i for i, ti in enumerate(t) if ti >= t_from]
    t, cd, cl = [t[i] for i in keep], [cd[i] for i in keep], [cl[i] for i in keep]
    mean = sum(cl) / len(cl)
    up = [t[k - 1] + (t[k] - t[k - 1]) * (mean - cl[k - 1]) / (cl[k] - cl[k - 1])
          for k in range(1, len(cl)) if cl[k - 1] < mean <= cl[k]]
    st = 0.1 / ((up[-1] - up[0]) / (len(up) - 1))
    err = lambda v, r: 100.0 * (v / r - 1.0)
    print(f"t_end {t[-1]:.3f}  St {st:.5f} ({err(st, ST):+.2f} %)  "
          f"C_D,max {max(cd):.5f} ({err(max(cd), CD_MAX):+.2f} %)  "
          f"C_L,max {max(cl):.5f} ({err(max(cl), CL_MAX):+.2f} %)")


if __name__ == "__main__":
    main()
