#!/usr/bin/env python3
"""Side-by-side run of vtank and the public ShipMMG Python package on the KVLCC2 L7 35 deg
starboard turning circle, same parameter set (Yasukawa & Yoshimura 2015), same approach speed,
propeller rpm and helm rate. Prints metrics, their differences and timings (min/median).

    python3 bench/maneuver/compare_shipmmg.py --shipmmg PATH [--vtank build/vtank]
        [--case examples/01_kvlcc2_turning/case.toml] [--reps 7] [--json OUT]

PATH is a checkout of https://github.com/ShipMMG/shipmmg (its folder holding shipmmg/); it is
only imported, never copied. Needs numpy and scipy (Debian python3-numpy, python3-scipy).
Without a working vtank (or with --peer-only) only the peer is run and timed.
See bench/maneuver/README.md for the model differences between the two codes.
"""

import argparse
import json
import math
import os
import statistics
import subprocess
import sys

from vtank_runner import (Timings, run_vtank, run_vtank_bench, turn_to_override,
                          vtank_command, vtank_metric)

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
DEG = math.pi / 180.0


def default_params():
    for p in (os.path.join(ROOT, "data", "maneuvering", "kvlcc2_mmg_yasukawa2015.json"),
              os.path.join(ROOT, "..", "shared", "data", "maneuvering",
                           "kvlcc2_mmg_yasukawa2015.json")):
        if os.path.exists(p):
            return p
    return None


def self_propulsion_rps(P, U, rho):
    """Propeller rps for X_P = R_0 at speed U on a straight course (beta = r = delta = 0, so
    w_P = w_P0 in every wake model): (1 - t_P) rho n^2 D^4 K_T(J) = 0.5 rho L d U^2 R'_0."""
    s, pr, hd = P["L7_model"], P["propeller"], P["hull_derivatives"]
    D = s["D_P_m"]
    ua = U * (1.0 - pr["w_P0_L7"])
    resistance = 0.5 * rho * s["Lpp_m"] * s["d_m"] * U * U * hd["R0_prime"]
    a = pr["k0"]
    b = pr["k1"] * ua / D
    c = pr["k2"] * (ua / D) ** 2 - resistance / ((1.0 - pr["t_P"]) * rho * D ** 4)
    return (-b + math.sqrt(b * b - 4.0 * a * c)) / (2.0 * a)


def peer_params(P, rho, x_P):
    """ShipMMG parameter objects from the shared JSON (L7 model)."""
    from shipmmg.mmg_3dof import Mmg3DofBasicParams, Mmg3DofManeuveringParams
    s, am, pr, ru, hd = (P["L7_model"], P["added_mass"], P["propeller"], P["rudder"],
                         P["hull_derivatives"])
    L, d = s["Lpp_m"], s["d_m"]
    m = rho * s["displacement_m3"]
    nd_mass, nd_inertia = 0.5 * rho * L ** 2 * d, 0.5 * rho * L ** 4 * d
    basic = Mmg3DofBasicParams(
        L_pp=L, B=s["B_m"], d=d, x_G=s["x_G_m"], D_p=s["D_P_m"], m=m,
        I_zG=m * (s["k_zz_over_L"] * L) ** 2, A_R=s["A_R_m2"], η=s["D_P_m"] / s["H_R_m"],
        m_x=am["m_x_prime"] * nd_mass, m_y=am["m_y_prime"] * nd_mass,
        J_z=am["J_z_prime"] * nd_inertia, f_α=ru["f_alpha"], ϵ=ru["epsilon"], t_R=ru["t_R"],
        x_R=ru["x_R_prime"] * L, a_H=ru["a_H"], x_H=ru["x_H_prime"] * L,
        γ_R_minus=ru["gamma_R_betaR_neg"], γ_R_plus=ru["gamma_R_betaR_pos"], l_R=ru["l_R_prime"],
        κ=ru["kappa"], t_P=pr["t_P"], w_P0=pr["w_P0_L7"], x_P=x_P)
    man = Mmg3DofManeuveringParams(
        k_0=pr["k0"], k_1=pr["k1"], k_2=pr["k2"], R_0_dash=hd["R0_prime"],
        **{f"{k}_dash": hd[k] for k in ("X_vv", "X_vr", "X_rr", "X_vvvv", "Y_v", "Y_r", "Y_vvv",
                                         "Y_vvr", "Y_vrr", "Y_rrr", "N_v", "N_r", "N_vvv",
                                         "N_vvr", "N_vrr", "N_rrr")})
    return basic, man


def run_peer(args, P, n_rps, U0, final_heading_deg, reps, rtol, atol, instant_rudder=False,
             x_P=None, u0=None):
    """Runs ShipMMG ``reps`` times; returns timings of the simulate call and the metrics."""
    import numpy as np
    from shipmmg.mmg_3dof import simulate_mmg_3dof
    rho = args.rho
    basic, man = peer_params(P, rho, P["propeller"]["x_P_prime"] if x_P is None else x_P)
    L = basic.L_pp
    rate = args.rudder_rate * DEG
    t_end = args.t_end
    # The peer takes rudder and rpm as sampled lists and splines them (natural cubic spline).
    time_list = np.arange(0.0, t_end + 1e-9, args.input_dt)
    delta = np.full_like(time_list, 35.0 * DEG) if instant_rudder else \
        np.minimum(rate * time_list, 35.0 * DEG)
    nps = np.full_like(time_list, n_rps)

    def heading_event(level):
        f = lambda t, X: X[5] - level  # noqa: E731
        f.direction = 1.0
        return f

    stop = heading_event(final_heading_deg * DEG)
    stop.terminal = True
    half = heading_event((final_heading_deg - 180.0) * DEG)
    events = [heading_event(0.5 * math.pi), heading_event(math.pi), stop, half]
    times, sol = Timings(), None
    for _ in range(reps):
        with times.measure():
            sol = simulate_mmg_3dof(basic, man, time_list, delta, nps,
                                    u0=U0 if u0 is None else u0, v0=0.0, r0=0.0, ρ=rho,
                                    method="RK45", events=events, rtol=rtol, atol=atol)
    if sol.status != 1:
        raise SystemExit(f"ShipMMG did not reach {final_heading_deg} deg within t_end = {t_end} s "
                         f"({sol.message}); raise --t-end")
    (t90, t180, tf), (y90, y180, yf) = [[e[0] for e in sol.t_events[:3]],
                                        [e[0] for e in sol.y_events[:3]]]
    out = {"t90_s": float(t90), "t180_s": float(t180), "t_final_s": float(tf),
           "advance_L": float(y90[3] / L), "transfer_L": float(y90[4] / L),
           "tactical_diameter_L": float(y180[4] / L), "n_rhs": int(sol.nfev),
           "n_steps": int(len(sol.t) - 1), "delta_max_deg": None}
    # dense track (for the distance to vtank's) and the largest rudder angle after the spline
    tt = np.linspace(0.0, tf, 20001)
    Y = sol.sol(tt)
    x, y, dl = Y[3], Y[4], Y[6]
    out["delta_max_deg"] = float(np.max(dl) / DEG)
    if final_heading_deg >= 360.0 and len(sol.y_events[3]):
        # as vtank: the distance between the positions 180 deg apart at the end of the turn, and
        # the speed and r' at the end
        yh = sol.y_events[3][0]
        out["steady_diameter_L"] = float(math.hypot(yf[3] - yh[3], yf[4] - yh[4]) / L)
        Uf = math.hypot(yf[0], yf[1])
        out["steady_speed_ratio"] = float(Uf / U0)
        out["steady_r_prime"] = float(yf[2] * L / Uf)
    out["track"] = (tt, x, y)
    return times, out


def peer_process_times(args, reps):
    """Wall time of a fresh python3 process that imports ShipMMG and runs the case once."""
    cmd = [sys.executable, os.path.abspath(__file__), "--worker", "--shipmmg", args.shipmmg,
           "--params", args.params, "--n-rps", repr(args.n_rps_used), "--u0", repr(args.u0),
           "--final-heading", repr(args.final_heading_used), "--t-end", repr(args.t_end)]
    times = Timings()
    for _ in range(reps):
        with times.measure(children=True):
            subprocess.run(cmd, check=True, capture_output=True)
    return times


def row_name_dt(name):
    return name.rsplit("dT", 1)[-1].strip()


def ms(ts):
    return f"{1e3 * min(ts):9.3f} / {1e3 * statistics.median(ts):9.3f}"


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--shipmmg", required=True, help="folder containing the shipmmg package")
    ap.add_argument("--vtank", default=os.path.join(ROOT, "build", "vtank"))
    ap.add_argument("--case", default=os.path.join(ROOT, "examples", "01_kvlcc2_turning",
                                                   "case.toml"))
    ap.add_argument("--set", action="append", default=[], help="--set passed on to vtank run")
    ap.add_argument("--turn-to", type=float, default=720.0,
                    help="heading change of vtank's starboard turning circle [deg] (default 720; "
                         "0 keeps the case's)")
    ap.add_argument("--vtank-bench", help="optional Google-benchmark binary of bench/maneuver")
    ap.add_argument("--params", default=default_params())
    ap.add_argument("--reps", type=int, default=7)
    ap.add_argument("--rho", type=float, default=1000.0, help="water density [kg/m^3]")
    ap.add_argument("--u0", type=float, default=None, help="approach speed [m/s] (default: "
                    "vtank's, else the parameter file's 1.179)")
    ap.add_argument("--n-rps", type=float, default=None, help="propeller rps (default: vtank's "
                    "approach rpm, else the self-propulsion point computed here)")
    ap.add_argument("--rudder-rate", type=float, default=None, help="helm rate [deg/s]")
    ap.add_argument("--final-heading", type=float, default=None, help="[deg] (default: vtank's)")
    ap.add_argument("--t-end", type=float, default=900.0)
    ap.add_argument("--input-dt", type=float, default=0.05,
                    help="sampling of the rudder/rpm lists handed to the peer [s]")
    ap.add_argument("--mmgdynamics", help="optional second peer: a nikpau/mmgdynamics checkout")
    ap.add_argument("--peer-only", action="store_true")
    ap.add_argument("--json", help="write all figures to this JSON file")
    ap.add_argument("--worker", action="store_true", help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    if not args.params or not os.path.exists(args.params):
        ap.error("parameter file not found (--params)")
    sys.path.insert(0, os.path.abspath(args.shipmmg))
    with open(args.params) as f:
        P = json.load(f)
    if args.rudder_rate is None:
        args.rudder_rate = P["approach"]["rudder_rate_deg_s_model_L7"]
    L = P["L7_model"]["Lpp_m"]
    if args.worker:
        run_peer(args, P, args.n_rps, args.u0, args.final_heading, 1, 1e-3, 1e-6)
        return 0

    vt = None
    if not args.peer_only:
        try:
            if args.turn_to > 0:
                args.set.append(turn_to_override(args, args.turn_to))
            vt_times, vt_doc, vt_ts, vt_name = run_vtank(args, args.reps)
            vt = {"times": vt_times, "doc": vt_doc, "ts": vt_ts, "name": vt_name}
        except (OSError, RuntimeError) as e:
            print(f"[vtank not run: {e}]\n", file=sys.stderr)
    if args.u0 is None:
        args.u0 = float(vt["ts"]["U_mps"][0]) if vt else P["approach"]["U0_model_mps"]
    n_sp = self_propulsion_rps(P, args.u0, args.rho)
    n_used = args.n_rps if args.n_rps is not None else \
        (float(vt["ts"]["n_rps"][0]) if vt and "n_rps" in vt["ts"] else n_sp)
    final = args.final_heading
    if final is None:
        final = float(abs(vt["ts"]["psi_deg"][-1] - vt["ts"]["psi_deg"][0])) if vt else 720.0
        final = math.floor(final * 1e6) / 1e6  # stay inside vtank's range
    args.n_rps_used, args.final_heading_used = n_used, final

    print(f"KVLCC2 L7 (Lpp {L} m), 35 deg starboard turning circle to {final:g} deg; "
          f"U0 = {args.u0:.4g} m/s, helm {args.rudder_rate:g} deg/s, rho = {args.rho:g} kg/m^3")
    print(f"propeller: n = {n_used:.5g} rps used for both codes (self-propulsion point from the "
          f"parameter file: {n_sp:.5g} rps; ShipMMG's tests use 17.95 rps)")
    print(f"peer: ShipMMG from {os.path.abspath(args.shipmmg)}; vtank: "
          f"{'`' + ' '.join(vtank_command(args, 'OUT')) + '`' if vt else 'not run'}\n")

    pt_tight, peer_tight = run_peer(args, P, n_used, args.u0, final, args.reps, 1e-8, 1e-10)
    pt_def, peer_def = run_peer(args, P, n_used, args.u0, final, args.reps, 1e-3, 1e-6)
    pt_proc = peer_process_times(args, max(3, args.reps // 2))
    # The peer as its own tests set the case up: 17.95 rps, x_P' = -0.69, rudder at 35 deg from
    # t = 0 (no helm rate), u0 = 2.29 * 0.512 m/s (1.172 m/s); default tolerance.
    _, peer_own = run_peer(args, P, 17.95, args.u0, final, 1, 1e-3, 1e-6, instant_rudder=True,
                           x_P=-0.69, u0=2.29 * 0.512)
    rows = [("ShipMMG, solve_ivp RK45 rtol 1e-8 (converged)", peer_tight),
            ("ShipMMG, solve_ivp RK45 rtol 1e-3 (its default)", peer_def),
            ("ShipMMG as in its own tests (17.95 rps, ...)", peer_own)]
    md_rows = []
    if args.mmgdynamics:
        src = os.path.join(os.path.abspath(args.mmgdynamics), "src")
        sys.path.insert(0, src if os.path.isdir(src) else os.path.abspath(args.mmgdynamics))
        import peer_mmgdynamics
        for dT in (0.1, 0.01):
            t = Timings()
            for _ in range(max(1, min(3, args.reps))):
                with t.measure():
                    _, row = peer_mmgdynamics.run(P, n_used, args.u0, final, args.rudder_rate,
                                                  dT, rho=args.rho, t_end=args.t_end)
            md_rows.append((f"mmgdynamics pstep, explicit Euler dT {dT:g} s", row, t))
        rows += [(name, row) for name, row, _ in md_rows]
    # Independent reference of the MMG standard (mmg_reference.py), then with ShipMMG's wake
    # model and reference point put in one at a time: attributes the vtank-ShipMMG difference.
    import mmg_reference
    ref_rows = []
    for label, wake, refp in (("standard MMG", "standard", "midship"),
                              ("+ ShipMMG wake exp(-4 beta_P^2)", "exp4", "midship"),
                              ("+ ShipMMG beta/U from v - x_G r", "standard", "shipmmg"),
                              ("+ both (ShipMMG's model)", "exp4", "shipmmg")):
        ref_rows.append((f"reference (DOP853 1e-11): {label}",
                         mmg_reference.turning(P, n_used, args.u0, final, args.rudder_rate,
                                               rho=args.rho, wake=wake, reference=refp,
                                               t_end=args.t_end)))
    rows += ref_rows
    result = {"reference": {n: r for n, r in ref_rows},
              "case": {"u0_mps": args.u0, "n_rps": n_used, "n_self_propulsion_rps": n_sp,
                       "final_heading_deg": final, "rudder_rate_degps": args.rudder_rate},
              "peer": {k: {kk: vv for kk, vv in v.items() if kk != "track"}
                       for k, v in (("tight", peer_tight), ("default", peer_def),
                                    ("own_setup", peer_own))}}
    cols = [("advance_L", "advance [L]"), ("transfer_L", "transfer [L]"),
            ("tactical_diameter_L", "tactical diam. [L]"),
            ("steady_diameter_L", "steady diam. [L]"), ("steady_speed_ratio", "U/U0 steady"),
            ("t90_s", "t(90°) [s]"), ("t180_s", "t(180°) [s]")]
    vt_row = None
    if vt:
        d = vt["doc"]
        vt_row = {"advance_L": vtank_metric(d, "advance_L"),
                  "transfer_L": vtank_metric(d, "transfer_L"),
                  "tactical_diameter_L": vtank_metric(d, "tactical_diameter_L"),
                  "steady_diameter_L": vtank_metric(d, "steady_turning_diameter_L",
                                                    "steady_diameter_L"),
                  "steady_speed_ratio": vtank_metric(d, "steady_speed_ratio"),
                  "t90_s": vtank_metric(d, "time_to_90_s", "t90_s", "time_to_90deg_s"),
                  "t180_s": vtank_metric(d, "time_to_180_s", "t180_s", "time_to_180deg_s")}
        rows.insert(0, (f"vtank ({vt['name']})", vt_row))
        result["vtank"] = {"metrics": vt_row, "maneuver": vt["name"]}
    w = 58
    print("Metrics".ljust(w) + "".join(f"{c[1]:>20}" for c in cols))
    for name, row in rows:
        print(name.ljust(w) + "".join(f"{row.get(k):20.4f}" if row.get(k) is not None
                                      else f"{'-':>20}" for k, _ in cols))
    if vt_row:
        print("ShipMMG (converged) - vtank".ljust(w) + "".join(
            f"{peer_tight[k] - vt_row[k]:+20.4f}" if vt_row.get(k) is not None
            and peer_tight.get(k) is not None else f"{'-':>20}" for k, _ in cols))
        import numpy as np
        ts = vt["ts"]
        cmd = ts.get("delta_cmd_deg", ts["delta_deg"])
        t_ord = float(ts["t_s"][np.flatnonzero(np.abs(cmd) > 1e-9)[0]])
        tt, px, py = peer_tight["track"]
        sel = (ts["t_s"] >= t_ord) & (ts["t_s"] - t_ord <= tt[-1])
        tv = ts["t_s"][sel] - t_ord
        dist = np.hypot(np.interp(tv, tt, px) - (ts["x_m"][sel] - ts["x_m"][sel][0]),
                        np.interp(tv, tt, py) - (ts["y_m"][sel] - ts["y_m"][sel][0]))
        print(f"largest distance between the two tracks at equal time: {dist.max() / L:.4f} L")
        result["track_distance_max_L"] = float(dist.max() / L)
        keys = [k for k, _ in cols if k.endswith("_L") or k == "steady_speed_ratio"]
        dv = max(abs(vt_row[k] - ref_rows[0][1][k]) for k in keys if vt_row.get(k) is not None)
        dp = max(abs(peer_tight[k] - ref_rows[3][1][k]) for k in keys)
        print(f"vtank vs the independent reference (standard MMG): largest difference {dv:.2e} "
              "(L, or U/U0)")
        print(f"ShipMMG (rtol 1e-8) vs the reference with ShipMMG's wake and reference point: "
              f"{dp:.2e}")
        result["vtank_vs_reference_max"] = dv
        result["shipmmg_vs_reference_with_its_model_max"] = dp
    print(f"\nShipMMG rudder input after its cubic spline: max {peer_tight['delta_max_deg']:.4f} "
          "deg (ordered 35 deg)")

    bench = {}
    if args.vtank_bench:
        try:
            bench = run_vtank_bench(args.vtank_bench, max(3, args.reps))
        except (OSError, RuntimeError, ValueError, KeyError) as e:
            print(f"[vtank benchmark not run: {e}]", file=sys.stderr)
    timing = []
    if vt:
        timing.append(("vtank run, whole process (--plots off)", vt["times"]))
    timing += [(f"vtank {n} (bench_maneuver)", t) for n, t in bench.items()]
    timing += [("ShipMMG simulate_mmg_3dof call, rtol 1e-8", pt_tight),
               ("ShipMMG simulate_mmg_3dof call, rtol 1e-3", pt_def),
               ("ShipMMG whole process (python3 start, imports)", pt_proc)]
    timing += [(f"{name.split(',')[0]} loop, dT {row_name_dt(name)}", t)
               for name, _, t in md_rows]
    print("\nTimings (this machine, one core each)".ljust(w) + "wall min / median [ms]".rjust(24)
          + "CPU min / median [ms]".rjust(24))
    for name, t in timing:
        print(name.ljust(w) + ms(t.wall).rjust(24) + ms(t.cpu).rjust(24))
    result["timings_s"] = {n: t.summary() for n, t in timing}
    ratios = {}
    if vt:
        ratios["process (ShipMMG python3 process / vtank run process)"] = (
            min(pt_proc.wall) / min(vt["times"].wall), min(pt_proc.cpu) / min(vt["times"].cpu))
    for n, t in bench.items():
        ratios[f"simulation (ShipMMG call rtol 1e-8 / vtank {n})"] = (
            min(pt_tight.wall) / min(t.wall), min(pt_tight.cpu) / min(t.cpu))
        ratios[f"simulation (ShipMMG call rtol 1e-3 / vtank {n})"] = (
            min(pt_def.wall) / min(t.wall), min(pt_def.cpu) / min(t.cpu))
    if ratios:
        print("\nSpeed ratios (min over repetitions)".ljust(w + 24) + "wall".rjust(12)
              + "CPU".rjust(12))
        for n, (rw, rc) in ratios.items():
            print(n.ljust(w + 24) + f"{rw:11.1f}x" + f"{rc:11.1f}x")
    result["speed_ratios_wall_cpu"] = ratios
    print(f"ShipMMG steps / right-hand sides: rtol 1e-8 {peer_tight['n_steps']} / "
          f"{peer_tight['n_rhs']}, rtol 1e-3 {peer_def['n_steps']} / {peer_def['n_rhs']}")
    for name, row, _ in md_rows:
        print(f"{name}: straight-course u-acceleration at the approach point "
              f"{row['approach_udot_mps2']:+.5f} m/s^2 (its wake formula gives w_P != w_P0 at "
              "beta_P = 0)")
        result.setdefault("mmgdynamics", {})[name] = row
    if args.json:
        with open(args.json + ".tmp", "w") as f:
            json.dump(result, f, indent=1)
        os.replace(args.json + ".tmp", args.json)
    return 0


if __name__ == "__main__":
    sys.exit(main())
