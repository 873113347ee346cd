#include "vtank/maneuver/mmg_hull.hpp"

#include <cmath>

namespace vtank::maneuver {

Loads MmgHull::loads(const Motion &m, const Particulars &ship, double /*U0*/) const {
  const double U2 = m.u * m.u + m.v * m.v;
  if (U2 <= 0.0) {
    return {};
  }
  const double U = std::sqrt(U2);
  const double v = m.v / U;
  const double r = m.r * ship.L / U;
  const double v2 = v * v, r2 = r * r;
  const double X = -p_.R0 + p_.X_vv * v2 + p_.X_vr * v * r + p_.X_rr * r2 + p_.X_vvvv * v2 * v2;
  const double Y = p_.Y_v * v + p_.Y_r * r + p_.Y_vvv * v2 * v + p_.Y_vvr * v2 * r +
                   p_.Y_vrr * v * r2 + p_.Y_rrr * r2 * r;
  const double N = p_.N_v * v + p_.N_r * r + p_.N_vvv * v2 * v + p_.N_vvr * v2 * r +
                   p_.N_vrr * v * r2 + p_.N_rrr * r2 * r;
  const double q = 0.5 * ship.rho * ship.L * ship.d * U2;
  return {q * X, q * Y, q * ship.L * N, 0.0};
}

} // namespace vtank::maneuver
