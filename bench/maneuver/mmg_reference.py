"""Independent reference of the MMG standard 3-DOF model (Yasukawa & Yoshimura 2015), written
from the paper's equations for the peer comparison (numpy/scipy only), with switches that put in
ShipMMG's two modelling differences one at a time:

- ``wake="standard"``: (1 - w_P)/(1 - w_P0) = 1 + [1 - exp(-C1 |beta_P|)](C2 - 1), C2 by the
  sign of beta_P; ``wake="exp4"``: w_P = w_P0 exp(-4 beta_P^2) (ShipMMG);
- ``reference="midship"``: U and beta from the midship velocities (the standard);
  ``reference="shipmmg"``: U and beta from v - x_G r while v' = v/U and the equations stay in
  midship form (ShipMMG).

Midship axes, x forward, y starboard; beta = atan(-v_m/u); rudder ramp at the helm rate from
t = 0; constant propeller rps. Integrated with scipy's DOP853 at rtol 1e-11, split at the end of
the rudder ramp so that the kink of delta(t) is a step boundary.
"""

import math

DEG = math.pi / 180.0


class Model:
    """The L7 model of the shared parameter file, in SI units."""

    def __init__(self, P, rho=1000.0, wake="standard", reference="midship"):
        s, am, pr, ru, hd = (P["L7_model"], P["added_mass"], P["propeller"], P["rudder"],
                             P["hull_derivatives"])
        self.L, self.d, self.rho = s["Lpp_m"], s["d_m"], rho
        self.m = rho * s["displacement_m3"]
        self.x_G = s["x_G_m"]
        self.I_zG = self.m * (s["k_zz_over_L"] * self.L) ** 2
        q2, q4 = 0.5 * rho * self.L ** 2 * self.d, 0.5 * rho * self.L ** 4 * self.d
        self.m_x, self.m_y, self.J_z = am["m_x_prime"] * q2, am["m_y_prime"] * q2, \
            am["J_z_prime"] * q4
        self.h = hd
        self.D, self.t_P, self.w_P0 = s["D_P_m"], pr["t_P"], pr["w_P0_L7"]
        self.k = (pr["k0"], pr["k1"], pr["k2"])
        self.x_P, self.C1 = pr["x_P_prime"], pr["C1"]
        self.C2 = (pr["C2_betaP_pos"], pr["C2_betaP_neg"])
        self.A_R, self.eta = s["A_R_m2"], s["D_P_m"] / s["H_R_m"]
        self.r = ru
        self.wake, self.reference = wake, reference

    def rhs(self, t, X, delta, n):
        u, v, r = X[0], X[1], X[2]
        psi = X[5]
        L, d, rho, h, ru = self.L, self.d, self.rho, self.h, self.r
        vb = v - self.x_G * r if self.reference == "shipmmg" else v
        U = math.hypot(u, vb)
        beta = math.atan2(-vb, u)
        vp, rp = v / U, r * L / U
        beta_P = beta - self.x_P * rp
        if self.wake == "exp4":
            one_minus_w = 1.0 - self.w_P0 * math.exp(-4.0 * beta_P ** 2)
        else:
            C2 = self.C2[0] if beta_P > 0.0 else self.C2[1]
            one_minus_w = (1.0 - self.w_P0) * (1.0 + (1.0 - math.exp(-self.C1 * abs(beta_P)))
                                               * (C2 - 1.0))
        J = u * one_minus_w / (n * self.D)
        KT = self.k[0] + self.k[1] * J + self.k[2] * J * J
        X_P = (1.0 - self.t_P) * rho * n * n * self.D ** 4 * KT
        beta_R = beta - ru["l_R_prime"] * rp
        gamma_R = ru["gamma_R_betaR_neg"] if beta_R < 0.0 else ru["gamma_R_betaR_pos"]
        v_R = U * gamma_R * beta_R
        u_R = ru["epsilon"] * u * one_minus_w * math.sqrt(
            self.eta * (1.0 + ru["kappa"] * (math.sqrt(1.0 + 8.0 * KT / (math.pi * J * J))
                                             - 1.0)) ** 2 + (1.0 - self.eta))
        alpha_R = delta - math.atan2(v_R, u_R)
        F_N = 0.5 * rho * self.A_R * (u_R ** 2 + v_R ** 2) * ru["f_alpha"] * math.sin(alpha_R)
        X_R = -(1.0 - ru["t_R"]) * F_N * math.sin(delta)
        Y_R = -(1.0 + ru["a_H"]) * F_N * math.cos(delta)
        N_R = -(ru["x_R_prime"] + ru["a_H"] * ru["x_H_prime"]) * L * F_N * math.cos(delta)
        q = 0.5 * rho * L * d * U * U
        X_H = q * (-h["R0_prime"] + h["X_vv"] * vp ** 2 + h["X_vr"] * vp * rp
                   + h["X_rr"] * rp ** 2 + h["X_vvvv"] * vp ** 4)
        Y_H = q * (h["Y_v"] * vp + h["Y_r"] * rp + h["Y_vvv"] * vp ** 3
                   + h["Y_vvr"] * vp ** 2 * rp + h["Y_vrr"] * vp * rp ** 2 + h["Y_rrr"] * rp ** 3)
        N_H = q * L * (h["N_v"] * vp + h["N_r"] * rp + h["N_vvv"] * vp ** 3
                       + h["N_vvr"] * vp ** 2 * rp + h["N_vrr"] * vp * rp ** 2
                       + h["N_rrr"] * rp ** 3)
        m, xG = self.m, self.x_G
        # (m + m_y) v' + x_G m r' = Y - (m + m_x) u r;  x_G m v' + I r' = N - x_G m u r
        Iz = self.I_zG + xG * xG * m + self.J_z
        b1 = Y_H + Y_R - (m + self.m_x) * u * r
        b2 = N_H + N_R - xG * m * u * r
        det = (m + self.m_y) * Iz - (xG * m) ** 2
        vdot = (b1 * Iz - xG * m * b2) / det
        rdot = ((m + self.m_y) * b2 - xG * m * b1) / det
        udot = (X_H + X_R + X_P + (m + self.m_y) * v * r + xG * m * r * r) / (m + self.m_x)
        return [udot, vdot, rdot, u * math.cos(psi) - v * math.sin(psi),
                u * math.sin(psi) + v * math.cos(psi), r]


def turning(P, n_rps, U0, final_heading_deg, rudder_rate_degps, rudder_deg=35.0, rho=1000.0,
            wake="standard", reference="midship", rtol=1e-11, atol=1e-12, t_end=900.0):
    """Metrics of a starboard turning circle, defined as vtank defines them."""
    from scipy.integrate import solve_ivp
    model = Model(P, rho, wake, reference)
    L = model.L
    rate, dmax = rudder_rate_degps * DEG, rudder_deg * DEG
    t_ramp = dmax / rate

    def heading(level, terminal=False):
        f = lambda t, X: X[5] - level  # noqa: E731
        f.direction, f.terminal = 1.0, terminal
        return f

    levels = [0.5 * math.pi, math.pi, (final_heading_deg - 180.0) * DEG]
    X0 = [U0, 0.0, 0.0, 0.0, 0.0, 0.0]
    ramp = solve_ivp(lambda t, X: model.rhs(t, X, rate * t, n_rps), (0.0, t_ramp), X0,
                     method="DOP853", rtol=rtol, atol=atol)
    hold = solve_ivp(lambda t, X: model.rhs(t, X, dmax, n_rps), (t_ramp, t_end),
                     ramp.y[:, -1], method="DOP853", rtol=rtol, atol=atol,
                     events=[heading(lv) for lv in levels]
                     + [heading(final_heading_deg * DEG, True)])
    (e90, e180, eh, ef) = [ev[0] for ev in hold.y_events]
    tf = hold.t_events[3][0]
    Uf = math.hypot(ef[0], ef[1])
    return {"advance_L": e90[3] / L, "transfer_L": e90[4] / L, "tactical_diameter_L": e180[4] / L,
            "steady_diameter_L": math.hypot(ef[3] - eh[3], ef[4] - eh[4]) / L,
            "steady_speed_ratio": Uf / U0, "t90_s": float(hold.t_events[0][0]),
            "t180_s": float(hold.t_events[1][0]), "t_final_s": float(tf)}
