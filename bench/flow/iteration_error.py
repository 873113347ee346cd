#!/usr/bin/env python3
"""Iteration error of a steady cavity solution: its centreline profiles against a tighter
solution of the same code on the same mesh (the discretisation error cancels).

    iteration_error.py foam CASE_DIR REF_CASE_DIR   # OpenFOAM cases (latest time's U and C)
    iteration_error.py vtank OUT_DIR REF_OUT_DIR    # vtank cfd outputs (u_/v_centreline.csv)

Prints max_err (max |difference| of u on x = 0.5 and v on y = 0.5 over the samples, divided by
the lid speed 1 m/s) and rms_err (RMS over both profiles). Each code is compared with itself
at its own sample points: OpenFOAM at the cell centres of the centre column/row, vtank at its
line samples.
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from ghia_rms import csv_profile, foam_profiles  # noqa: E402


def profiles(mode, where):
    if mode == "foam":
        us, vs = foam_profiles(where)
        return dict(us), dict(vs)
    us = csv_profile(os.path.join(where, "u_centreline.csv"))
    vs = csv_profile(os.path.join(where, "v_centreline.csv"))
    return dict(us), dict(vs)


def main():
    if len(sys.argv) != 4 or sys.argv[1] not in ("foam", "vtank"):
        sys.exit(__doc__)
    mode = sys.argv[1]
    a_u, a_v = profiles(mode, sys.argv[2])
    b_u, b_v = profiles(mode, sys.argv[3])
    diffs = []
    for a, b in ((a_u, b_u), (a_v, b_v)):
        if set(a) != set(b):
            sys.exit("the two solutions are sampled at different points")
        diffs += [a[k] - b[k] for k in a]
    max_err = max(abs(d) for d in diffs)
    rms_err = math.sqrt(sum(d * d for d in diffs) / len(diffs))
    print(f"max_err={max_err:.3e} rms_err={rms_err:.3e}")


if __name__ == "__main__":
    main()
