#!/usr/bin/env python3
"""Writes the synthetic contract-C run folder used by the tests (numpy only, no vtank needed).

Three analytic maneuvers of a 7 m ship at U = 1 m/s with zero drift, for which the constructions
are known in closed form:
- ``turning_35_starboard``: straight approach, then a circle of radius R = 2.6 L from the rudder
  order at t = 0 (advance = transfer = R, tactical diameter = 2R = 5.2 L, which fails IMO's 5 L);
- ``zigzag_10_10_starboard``: heading psi = A sin(w t) with A = 15 deg, rudder +-10 deg switched
  when |psi| reaches b = 10 deg (every overshoot angle is A - b = 5 deg);
- ``spiral``: steady r' from delta = -20 r' + 400 r'^3 (an unstable ship with a hysteresis loop
  of +-1.72 deg), held 50 s per rudder angle, with first-order settling to the steady value.

Usage: make_fixtures.py [OUTPUT_DIR] (default: fixtures/run_synthetic beside this script).
"""

import json
import math
import os
import sys

import numpy as np

L, B, U = 7.0, 1.27, 1.0
DEG = math.pi / 180.0
COLUMNS = ["t_s", "x_m", "y_m", "psi_deg", "u_mps", "v_mps", "r_degps", "U_mps", "beta_deg",
           "delta_deg", "delta_cmd_deg", "n_rps", "thrust_N", "X_H_N", "Y_H_N", "N_H_Nm", "X_R_N",
           "Y_R_N", "N_R_Nm", "X_P_N"]
SHIP = {"name": "Synthetic tanker", "L_m": L, "B_m": B, "U0_mps": U, "scale": "model"}


def write_csv(path, cols):
    n = len(cols["t_s"])
    full = {c: cols.get(c, np.zeros(n)) for c in COLUMNS}
    full["u_mps"] = cols.get("u_mps", np.full(n, U))
    full["U_mps"] = cols.get("U_mps", np.full(n, U))
    full["n_rps"] = np.full(n, 10.0)
    with open(path, "w", encoding="utf-8") as f:
        f.write(",".join(COLUMNS) + "\n")
        for i in range(n):
            f.write(",".join(f"{full[c][i]:.10g}" for c in COLUMNS) + "\n")


def integrate_position(t, psi):
    """x, y of a point moving at U along heading psi(t) (trapezoidal on a fine grid)."""
    dx, dy = U * np.cos(psi), U * np.sin(psi)
    dt = np.diff(t)
    x = np.concatenate([[0.0], np.cumsum(0.5 * (dx[1:] + dx[:-1]) * dt)])
    y = np.concatenate([[0.0], np.cumsum(0.5 * (dy[1:] + dy[:-1]) * dt)])
    return x, y


def write_json(path, doc):
    with open(path, "w", encoding="utf-8") as f:
        json.dump(doc, f, indent=1)
        f.write("\n")


def turning(folder):
    R = 2.6 * L
    r = U / R
    t = np.arange(-10.0, 720 * DEG / r + 0.5, 0.5)
    on = t >= 0.0
    psi = np.where(on, r * t, 0.0)
    x = np.where(on, R * np.sin(psi), U * t)
    y = np.where(on, R * (1.0 - np.cos(psi)), 0.0)
    cmd = np.where(on, 35.0, 0.0)
    write_csv(os.path.join(folder, "timeseries.csv"),
              {"t_s": t, "x_m": x, "y_m": y, "psi_deg": psi / DEG,
               "r_degps": np.where(on, r, 0) / DEG,
               "delta_deg": cmd, "delta_cmd_deg": cmd})
    write_json(os.path.join(folder, "metrics.json"), {
        "maneuver": {"kind": "turning_circle", "rudder_deg": 35.0, "side": "starboard"},
        "ship": SHIP,
        "metrics": {"advance_m": R, "advance_L": R / L, "transfer_m": R, "transfer_L": R / L,
                    "tactical_diameter_m": 2 * R, "tactical_diameter_L": 2 * R / L,
                    "steady_turning_diameter_m": 2 * R, "time_to_90_s": 0.5 * math.pi / r,
                    "time_to_180_s": math.pi / r, "steady_speed_ratio": 1.0},
        "imo": [{"criterion": "advance", "value": R / L, "limit": 4.5, "unit": "L", "pass": True},
                {"criterion": "tactical_diameter", "value": 2 * R / L, "limit": 5.0, "unit": "L",
                 "pass": False}],
        "events": [{"name": "rudder_order", "t_s": 0.0, "x_m": 0.0, "y_m": 0.0, "psi_deg": 0.0}],
    })


def zigzag(folder, a=10.0, b=10.0, A=15.0, period=60.0):
    w = 2 * math.pi / period
    tf = np.linspace(0.0, 2.5 * period, 20001)
    psi_deg = A * np.sin(w * tf)
    x, y = integrate_position(tf, psi_deg * DEG)
    ts = math.asin(b / A) / w  # first execute
    # commanded rudder: +a until psi first reaches +b, then alternating at each |psi| = b crossing
    crossings = sorted([ts + k * period / 2 for k in range(0, 5)]
                       + [period / 2 - ts + k * period / 2 for k in range(0, 5)])
    exec_times = [c for k, c in enumerate(crossings) if k % 2 == 0]  # rising at +b, falling at -b
    cmd = np.full_like(tf, a)
    for k, te in enumerate(exec_times):
        cmd[tf >= te] = -a if k % 2 == 0 else a
    sub = slice(None, None, 40)  # 0.3 s output interval
    write_csv(os.path.join(folder, "timeseries.csv"),
              {"t_s": tf[sub], "x_m": x[sub], "y_m": y[sub], "psi_deg": psi_deg[sub],
               "r_degps": (A * w * np.cos(w * tf))[sub], "delta_deg": cmd[sub],
               "delta_cmd_deg": cmd[sub]})
    L_over_V = L / U
    write_json(os.path.join(folder, "metrics.json"), {
        "maneuver": {"kind": "zigzag", "rudder_deg": a, "heading_deg": b, "first": "starboard"},
        "ship": SHIP,
        "metrics": {"first_overshoot_deg": A - b, "second_overshoot_deg": A - b,
                    "initial_turning_time_s": ts, "period_s": period},
        "imo": [{"criterion": "zz10_first_overshoot", "value": A - b, "limit": 10.0, "unit": "deg",
                 "pass": True},
                {"criterion": "zz10_second_overshoot", "value": A - b, "limit": 25.0,
                 "unit": "deg", "pass": True}],
        "events": [{"name": f"execute_{k + 2}", "t_s": te, "x_m": 0.0, "y_m": 0.0,
                    "psi_deg": b if k % 2 == 0 else -b} for k, te in enumerate(exec_times)],
        "L_over_V_s": L_over_V,
    })


def spiral_steady(delta, previous):
    """Steady r' of delta = -20 r' + 400 r'^3 on the branch continuing from ``previous``."""
    roots = np.roots([400.0, 0.0, -20.0, -delta])
    real = roots[np.abs(roots.imag) < 1e-9].real
    return float(real[np.argmin(np.abs(real - previous))])


def spiral(folder, hold=50.0, dt=1.0, tau=5.0):
    deltas = [15, 10, 5, 3, 2, 1, 0, -1, -2, -3, -5, -10, -15, -10, -5, -3, -2, -1, 0, 1, 2, 3, 5,
              10, 15]
    r_prev = spiral_steady(15.0, 0.5)
    t_all, r_all, cmd_all = [], [], []
    for k, d in enumerate(deltas):
        r_ss = spiral_steady(float(d), r_prev)
        tt = np.arange(0.0, hold, dt)
        r_all.append(r_ss + (r_prev - r_ss) * np.exp(-tt / tau))
        t_all.append(k * hold + tt)
        cmd_all.append(np.full_like(tt, float(d)))
        r_prev = r_ss
    t = np.concatenate(t_all)
    r_prime = np.concatenate(r_all)
    r = r_prime * U / L
    psi = np.concatenate([[0.0], np.cumsum(0.5 * (r[1:] + r[:-1]) * np.diff(t))])
    x, y = integrate_position(t, psi)
    cmd = np.concatenate(cmd_all)
    write_csv(os.path.join(folder, "timeseries.csv"),
              {"t_s": t, "x_m": x, "y_m": y, "psi_deg": psi / DEG, "r_degps": r / DEG,
               "delta_deg": cmd, "delta_cmd_deg": cmd})
    write_json(os.path.join(folder, "metrics.json"), {
        "maneuver": {"kind": "spiral", "hold_s": hold},
        "ship": SHIP,
        "metrics": {"loop_width_deg": 2 * 1.7213259316477407, "loop_height_r_prime": 0.2581988897},
        "imo": [],
        "events": [],
    })


def main(argv):
    out = argv[1] if len(argv) > 1 else os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                                      "fixtures", "run_synthetic")
    for name, make in (("turning_35_starboard", turning), ("zigzag_10_10_starboard", zigzag),
                       ("spiral", spiral)):
        os.makedirs(os.path.join(out, name), exist_ok=True)
        make(os.path.join(out, name))
    write_json(os.path.join(out, "summary.json"), {"maneuvers": [
        "turning_35_starboard", "zigzag_10_10_starboard", "spiral"]})
    with open(os.path.join(out, "resolved_case.toml"), "w", encoding="utf-8") as f:
        f.write('format_version = 1\n\n[ship]\nname = "Synthetic tanker"\nscale = "model"\n'
                "L_m = 7.0\nB_m = 1.27\nd_m = 0.46\ndisplacement_m3 = 3.27\n\n"
                "[approach]\nU0_mps = 1.0\n")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
