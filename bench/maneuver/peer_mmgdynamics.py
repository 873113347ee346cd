"""Second peer for compare_shipmmg.py: nikpau/mmgdynamics (v1.0.8), run with its own stepping.

Its `pstep` advances u, v, r with an explicit Euler step of size dT and the position with the
trapezoidal rule; we build its `Vessel` from the same shared parameter file and call `pstep`
in a loop with the same rudder ramp and rpm. Only imported from the folder given on the command
line (its `src/`), never copied.
"""

import math
import time

DEG = math.pi / 180.0


def vessel_from_params(P, rho):
    from mmgdynamics.structs import Vessel
    s, am, pr, ru, hd = (P["L7_model"], P["added_mass"], P["propeller"], P["rudder"],
                         P["hull_derivatives"])
    L = s["Lpp_m"]
    kw = dict(rho=rho, rho_air=1.225, C_b=s["C_b"], Lpp=L, B=s["B_m"], d=s["d_m"],
              w_P0=pr["w_P0_L7"], x_G=s["x_G_m"], x_P=pr["x_P_prime"] * L, D_p=s["D_P_m"],
              l_R=ru["l_R_prime"], eta=s["D_P_m"] / s["H_R_m"], kappa=ru["kappa"],
              A_R=s["A_R_m2"], epsilon=ru["epsilon"], t_R=ru["t_R"], t_P=pr["t_P"],
              x_H_dash=ru["x_H_prime"], a_H=ru["a_H"], A_Fw=0.0, A_Lw=0.0,
              R_0_dash=hd["R0_prime"], displ=s["displacement_m3"],
              m_x_dash=am["m_x_prime"], m_y_dash=am["m_y_prime"], J_z_dash=am["J_z_prime"],
              k_0=pr["k0"], k_1=pr["k1"], k_2=pr["k2"], C_1=pr["C1"],
              C_2_plus=pr["C2_betaP_pos"], C_2_minus=pr["C2_betaP_neg"],
              gamma_R_plus=ru["gamma_R_betaR_pos"], gamma_R_minus=ru["gamma_R_betaR_neg"],
              f_alpha=ru["f_alpha"])
    kw.update({f"{k}_dash": hd[k] for k in ("X_vv", "X_vr", "X_rr", "X_vvvv", "Y_v", "Y_r",
                                             "Y_vvv", "Y_vvr", "Y_vrr", "Y_rrr", "N_v", "N_r",
                                             "N_vvv", "N_vvr", "N_vrr", "N_rrr")})
    return Vessel(**kw)


def run(P, n_rps, U0, final_heading_deg, rudder_rate_degps, dT, rho=1000.0, t_end=900.0):
    """One turning circle; returns (seconds spent in the stepping loop, metrics dict)."""
    import numpy as np
    import mmgdynamics as mmg
    vessel = vessel_from_params(P, rho)
    L = vessel.Lpp
    uvr = np.array([U0, 0.0, 0.0])
    pos = [0.0, 0.0]
    psi_wrapped, psi_total = 0.0, 0.0
    t = 0.0
    hist = [(0.0, 0.0, 0.0, 0.0, U0)]
    crossings = {}
    t0 = time.perf_counter()
    while psi_total < final_heading_deg * DEG and t < t_end:
        delta = min(rudder_rate_degps * DEG * t, 35.0 * DEG)
        uvr, eta = mmg.pstep(X=uvr, pos=pos, vessel=vessel, dT=dT, nps=n_rps, delta=delta,
                             psi=psi_wrapped)
        x, y, new_wrapped = eta
        step = (new_wrapped - psi_wrapped + math.pi) % (2 * math.pi) - math.pi
        psi_total += step
        psi_wrapped = new_wrapped
        pos = [x, y]
        t += dT
        prev = hist[-1]
        hist.append((t, x, y, psi_total, math.hypot(uvr[0], uvr[1])))
        for deg in (90, 180):
            if deg not in crossings and psi_total >= deg * DEG:
                f = (deg * DEG - prev[3]) / (psi_total - prev[3])
                crossings[deg] = tuple(prev[k] + f * (hist[-1][k] - prev[k]) for k in range(3))
    elapsed = time.perf_counter() - t0
    out = {"n_steps": len(hist) - 1}
    if 90 in crossings:
        out.update(t90_s=crossings[90][0], advance_L=crossings[90][1] / L,
                   transfer_L=crossings[90][2] / L)
    if 180 in crossings:
        out.update(t180_s=crossings[180][0], tactical_diameter_L=crossings[180][2] / L)
    h = np.array(hist)
    if final_heading_deg >= 360.0:
        # as vtank: positions 180 deg apart at the end of the turn (linear between steps)
        target = h[-1, 3] - math.pi
        j = int(np.searchsorted(h[:, 3], target))
        f = (target - h[j - 1, 3]) / (h[j, 3] - h[j - 1, 3])
        xh, yh = (h[j - 1, 1:3] + f * (h[j, 1:3] - h[j - 1, 1:3]))
        out["steady_diameter_L"] = float(math.hypot(h[-1, 1] - xh, h[-1, 2] - yh) / L)
        out["steady_speed_ratio"] = float(h[-1, 4] / U0)
    # straight-course check of its wake formula: u-acceleration at the approach point
    udot = mmg.step(X=np.array([U0, 0.0, 0.0]), vessel=vessel, dT=1.0, nps=n_rps, delta=0.0,
                    psi=0.0)[0]
    out["approach_udot_mps2"] = float(udot)
    return elapsed, out
