#pragma once
// KVLCC2 L7 model definition built in code for tests (values of
// data/maneuvering/kvlcc2_mmg_yasukawa2015.json: Yasukawa & Yoshimura 2015, Tables 2-4).
#include "vtank/core/units.hpp"
#include "vtank/maneuver/mmg_hull.hpp"
#include "vtank/maneuver/ship.hpp"

#include <memory>

namespace vtank::maneuver::testing {

inline MmgHullParams kvlcc2_hull() {
  MmgHullParams h;
  h.R0 = 0.022;
  h.X_vv = -0.040, h.X_vr = 0.002, h.X_rr = 0.011, h.X_vvvv = 0.771;
  h.Y_v = -0.315, h.Y_r = 0.083, h.Y_vvv = -1.607, h.Y_vvr = 0.379, h.Y_vrr = -0.391,
  h.Y_rrr = 0.008;
  h.N_v = -0.137, h.N_r = -0.049, h.N_vvv = -0.030, h.N_vvr = -0.294, h.N_vrr = 0.055,
  h.N_rrr = -0.013;
  return h;
}

inline MmgRudderParams kvlcc2_rudder() {
  MmgRudderParams r;
  r.A_R = 0.0539, r.H_R = 0.345, r.f_alpha = 2.747;
  r.t_R = 0.387, r.a_H = 0.312, r.x_H = -0.464, r.x_R = -0.5;
  r.gamma_R_neg = 0.395, r.gamma_R_pos = 0.640, r.l_R = -0.710;
  r.epsilon = 1.09, r.kappa = 0.50;
  return r;
}

inline PropellerParams kvlcc2_propeller() {
  PropellerParams p;
  p.D = 0.216, p.t_P = 0.220, p.w_P0 = 0.40, p.x_P = -0.48;
  p.C1 = 2.0, p.C2_pos = 1.6, p.C2_neg = 1.1;
  p.open_water = std::make_shared<PolynomialKt>(std::vector<double>{0.2931, -0.2753, -0.1385});
  return p;
}

inline Ship kvlcc2_l7() {
  Ship s;
  auto &pa = s.particulars;
  pa.name = "KVLCC2 L7";
  pa.citation = "Yasukawa & Yoshimura (2015), J. Mar. Sci. Technol. 20:37-52";
  pa.L = 7.0, pa.B = 1.27, pa.d = 0.46, pa.displacement = 3.27, pa.x_G = 0.25;
  pa.rho = 1000.0, pa.nu = 1.139e-6, pa.k_zz = 0.25, pa.scale = 320.0 / 7.0;
  pa.m_x_prime = 0.022, pa.m_y_prime = 0.223, pa.J_z_prime = 0.011;
  s.hull = std::make_shared<MmgHull>(kvlcc2_hull());
  s.propellers.emplace_back(kvlcc2_propeller());
  s.rudders.emplace_back(kvlcc2_rudder());
  s.steering.max_angle = units::deg_to_rad(35.0);
  s.steering.rate = units::deg_to_rad(15.68);
  s.approach_speed = 1.179;
  return s;
}

} // namespace vtank::maneuver::testing
