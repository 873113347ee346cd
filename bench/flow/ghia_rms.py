#!/usr/bin/env python3
"""Centreline error of a lid-driven cavity solution against Ghia, Ghia & Shin (1982).

    ghia_rms.py foam CASE_DIR RE DATA_DIR   # OpenFOAM case: latest time's U and C (ASCII)
    ghia_rms.py csv U_CSV V_CSV RE DATA_DIR # vtank centreline CSVs: "y,u" on x = 0.5, "x,v" on y = 0.5

Prints rms_u, rms_v (RMS of the differences at Ghia's points, divided by the lid speed 1 m/s)
and rms (both profiles together). Profiles are linearly interpolated between samples; the wall
values (u = 0 or 1, v = 0) close them at the ends. For an OpenFOAM case on an N×N unit cavity the
centreline values are those of the cell column (row) through x = 0.5 (odd N) or the mean of the
two columns either side (even N).
"""
import csv
import os
import re
import sys


def read_ghia(path, key):
    rows = [r for r in csv.DictReader(line for line in open(path) if not line.startswith("#"))]
    return [(float(r["y" if key == "u" else "x"]), float(r[key])) for r in rows]


def interp(samples, s):
    samples = sorted(samples)
    for (s0, f0), (s1, f1) in zip(samples, samples[1:]):
        if s0 <= s <= s1:
            return f0 + (f1 - f0) * (s - s0) / (s1 - s0) if s1 > s0 else f0
    raise ValueError(f"{s} outside the sampled range")


def foam_list(path):
    text = open(path).read()
    m = re.search(r"internalField\s+nonuniform\s+List<vector>\s*(\d+)\s*\(", text)
    if not m:
        sys.exit(f"{path}: no nonuniform vector internalField (ASCII needed)")
    n = int(m.group(1))
    vals = re.findall(r"\(([^()]+)\)", text[m.end():])[:n]
    return [tuple(float(x) for x in v.split()) for v in vals]


def foam_profiles(case):
    times = [d for d in os.listdir(case) if re.fullmatch(r"[0-9.eE+-]+", d) and d != "0"]
    latest = max(times, key=float)
    u = foam_list(os.path.join(case, latest, "U"))
    c = foam_list(os.path.join(case, latest, "C"))
    xs = sorted({round(p[0], 12) for p in c})
    n = len(xs)

    def line(axis, other):  # values along `axis` at the centre of `other`
        mid = [xs[n // 2]] if n % 2 else [xs[n // 2 - 1], xs[n // 2]]
        acc = {}
        for p, v in zip(c, u):
            if round(p[other], 12) in mid:
                acc.setdefault(round(p[axis], 12), []).append(v)
        return {k: [sum(x[i] for x in vs) / len(vs) for i in range(3)] for k, vs in acc.items()}

    uline = line(1, 0)
    vline = line(0, 1)
    us = [(0.0, 0.0)] + [(y, v[0]) for y, v in uline.items()] + [(1.0, 1.0)]
    vs = [(0.0, 0.0)] + [(x, v[1]) for x, v in vline.items()] + [(1.0, 0.0)]
    return us, vs


def csv_profile(path):
    rows = [r for r in csv.reader(line for line in open(path) if not line.startswith("#"))]
    return [(float(a), float(b)) for a, b in rows[1:]]


def main():
    mode = sys.argv[1]
    if mode == "foam":
        us, vs = foam_profiles(sys.argv[2])
        re_, data = sys.argv[3], sys.argv[4]
    else:
        us, vs = csv_profile(sys.argv[2]), csv_profile(sys.argv[3])
        re_, data = sys.argv[4], sys.argv[5]
    gu = read_ghia(os.path.join(data, f"ghia_cavity_re{re_}_u_vertical_centerline.csv"), "u")
    gv = read_ghia(os.path.join(data, f"ghia_cavity_re{re_}_v_horizontal_centerline.csv"), "v")
    du = [interp(us, y) - u for y, u in gu]
    dv = [interp(vs, x) - v for x, v in gv]
    rms = lambda d: (sum(e * e for e in d) / len(d)) ** 0.5
    line = f"rms_u={rms(du):.5f} rms_v={rms(dv):.5f} rms={rms(du + dv):.5f}"
    # Ghia's Table II, Re 400, x = 0.9063: v = -0.23827 breaks the profile (its neighbours are
    # -0.22847 and -0.44993; every solver here misses it by ~0.18): a known misprint.
    bad = [i for i, (x, _) in enumerate(gv) if re_ == "400" and abs(x - 0.9063) < 1e-9]
    if bad:
        dv2 = [e for i, e in enumerate(dv) if i not in bad]
        line += f" rms_v_without_misprint={rms(dv2):.5f} rms_without_misprint={rms(du + dv2):.5f}"
    print(line)


if __name__ == "__main__":
    main()
