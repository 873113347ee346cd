#include "vtank/maneuver/mmg_rudder.hpp"

#include "vtank/core/error.hpp"

#include <cmath>
#include <numbers>

namespace vtank::maneuver {

MmgRudder::MmgRudder(MmgRudderParams params) : p_(params) {
  if (!(p_.A_R > 0.0) || !(p_.H_R > 0.0)) {
    throw InputError("rudder A_R and H_R must be positive");
  }
  f_alpha_ = p_.f_alpha ? *p_.f_alpha : fujii_f_alpha(p_.A_R, p_.H_R);
}

double MmgRudder::fujii_f_alpha(double A_R, double H_R) {
  const double aspect = H_R * H_R / A_R;
  return 6.13 * aspect / (aspect + 2.25);
}

RudderPoint MmgRudder::evaluate(double delta, double U, double beta, double r_prime,
                                const PropellerPoint &prop, double D,
                                const Particulars &ship) const {
  RudderPoint rp;
  const double eta = D / p_.H_R;
  // u_P √(1 + 8K_T/(πJ²)) written as √(u_P² + 8K_T n²D²/π): finite at J → 0 (bollard pull).
  const double uP = prop.u_P;
  double slip = 0.0;
  if (prop.n > 0.0 && uP >= 0.0) {
    const double arg = uP * uP + 8.0 * prop.KT * prop.n * prop.n * D * D / std::numbers::pi;
    slip = std::sqrt(std::max(arg, 0.0)) - uP;
  }
  const double a = uP + p_.kappa * slip;
  rp.u_R = p_.epsilon * std::sqrt(eta * a * a + (1.0 - eta) * uP * uP);
  const double beta_R = beta - p_.l_R * r_prime;
  const double gamma = beta_R < 0.0 ? p_.gamma_R_neg : p_.gamma_R_pos;
  rp.v_R = U * gamma * beta_R;
  rp.alpha_R = delta - std::atan2(rp.v_R, rp.u_R);
  const double UR2 = rp.u_R * rp.u_R + rp.v_R * rp.v_R;
  rp.F_N = 0.5 * ship.rho * p_.A_R * UR2 * f_alpha_ * std::sin(rp.alpha_R);
  const double s = std::sin(delta), c = std::cos(delta);
  rp.loads.X = -(1.0 - p_.t_R) * rp.F_N * s;
  rp.loads.Y = -(1.0 + p_.a_H) * rp.F_N * c;
  rp.loads.N = -(p_.x_R + p_.a_H * p_.x_H) * ship.L * rp.F_N * c - p_.y * rp.loads.X;
  rp.loads.K = -p_.z * rp.loads.Y;
  return rp;
}

} // namespace vtank::maneuver
