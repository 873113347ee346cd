#include "vtank/maneuver/propeller.hpp"

#include "vtank/core/error.hpp"

#include <cmath>
#include <numbers>

namespace vtank::maneuver {

Propeller::Propeller(PropellerParams params) : p_(std::move(params)) {
  if (!(p_.D > 0.0)) {
    throw InputError("propeller diameter D must be positive");
  }
  if (!p_.open_water) {
    throw InputError("propeller needs an open_water model");
  }
  if (p_.t_P < 0.0 || p_.t_P >= 1.0 || p_.w_P0 < 0.0 || p_.w_P0 >= 1.0) {
    throw InputError("propeller t_P and w_P0 must lie in [0, 1)");
  }
}

PropellerPoint Propeller::evaluate(double u, double beta, double r_prime, double n, double rho,
                                   double nu) const {
  const double beta_P = beta - p_.x_P * r_prime;
  const double C2 = beta_P > 0.0 ? p_.C2_pos : p_.C2_neg;
  const double one_minus_w =
      (1.0 - p_.w_P0) * (1.0 + (1.0 - std::exp(-p_.C1 * std::abs(beta_P))) * (C2 - 1.0));
  PropellerPoint pt;
  pt.n = n;
  pt.u_P = u * one_minus_w;
  const double D = p_.D;
  const auto &ow = *p_.open_water;
  if (n > 0.0 && (pt.u_P >= 0.0 || !ow.has_four_quadrant())) {
    pt.J = pt.u_P / (n * D);
    double Rn = 0.0;
    if (const double c = ow.chord_075_over_D(); c > 0.0) {
      const double vt = 0.75 * std::numbers::pi * n * D;
      Rn = c * D * std::sqrt(pt.u_P * pt.u_P + vt * vt) / nu;
    }
    pt.KT = ow.kt(pt.J, Rn);
    pt.thrust = rho * n * n * D * D * D * D * pt.KT;
  } else if (n != 0.0 || ow.has_four_quadrant()) {
    // Four-quadrant form: β = atan2(V_A, 0.7πnD), T = C_T* ½ρ(V_A² + (0.7πnD)²) πD²/4.
    const double vt = 0.7 * std::numbers::pi * n * D;
    const double ct = ow.ct_star(std::atan2(pt.u_P, vt));
    pt.thrust = ct * 0.5 * rho * (pt.u_P * pt.u_P + vt * vt) * std::numbers::pi * D * D / 4.0;
    if (n != 0.0) {
      pt.J = pt.u_P / (n * D);
      pt.KT = pt.thrust / (rho * n * n * D * D * D * D);
    }
  }
  return pt;
}

} // namespace vtank::maneuver
