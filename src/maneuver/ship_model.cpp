#include "vtank/maneuver/ship_model.hpp"

#include "vtank/core/error.hpp"
#include "vtank/core/units.hpp"

#include <Eigen/LU>

#include <cmath>

namespace vtank::maneuver {

ShipModel::ShipModel(Ship ship) : ship_(std::move(ship)) {
  ship_.validate();
  const Particulars &pa = ship_.particulars;
  m_ = pa.mass();
  const double ms = pa.mass_scale();
  mx_ = pa.m_x_prime * ms;
  my_ = pa.m_y_prime * ms;
  const double Jz = pa.J_z_prime * ms * pa.L * pa.L;
  const double xG = pa.x_G;
  Eigen::Matrix4d M = Eigen::Matrix4d::Zero();
  M(0, 0) = m_ + mx_;
  M(1, 1) = m_ + my_;
  M(1, 2) = M(2, 1) = xG * m_;
  M(2, 2) = pa.I_zG() + xG * xG * m_ + Jz;
  if (pa.roll) {
    const auto &roll = *pa.roll;
    zg_ = -roll.z_G;
    const double Ix = m_ * (roll.k_xx * pa.B) * (roll.k_xx * pa.B) + m_ * zg_ * zg_;
    const double Jx = roll.J_x_prime * ms * pa.L * pa.L;
    M(1, 3) = M(3, 1) = -m_ * zg_;
    M(3, 3) = Ix + Jx;
    restoring_ = pa.rho * units::g0 * pa.displacement * roll.GM;
    roll_damping_ = 2.0 * roll.damping_ratio * std::sqrt(restoring_ * (Ix + Jx));
  } else {
    M(3, 3) = 1.0;
  }
  inverse_mass_ = M.inverse();
}

void ShipModel::derivative(const State &y, double delta, double n, double U0, State &dydt,
                           LoadBreakdown *out) const {
  const Particulars &pa = ship_.particulars;
  const double u = y[iu], v = y[iv], r = y[ir], psi = y[ipsi];
  const double U = std::sqrt(u * u + v * v);
  // β = atan(−v_m/u) as in the paper (also astern: no ±π jump when u < 0 and v = ±0).
  const double beta = u != 0.0 ? std::atan(-v / u) : (U > 0.0 ? std::atan2(-v, u) : 0.0);
  const double r_prime = U > 0.0 ? r * pa.L / U : 0.0;
  const Motion motion{u, v, r, has_roll() ? y[iphi] : 0.0, has_roll() ? y[ip] : 0.0};

  const Loads hull = ship_.hull->loads(motion, pa, U0);
  Loads prop_loads, rudder_loads;
  double thrust = 0.0;
  // At most a few propellers: evaluate each once and keep the points for the rudders.
  PropellerPoint points[4];
  const std::size_t n_prop = ship_.propellers.size();
  for (std::size_t i = 0; i < n_prop; ++i) {
    const Propeller &prop = ship_.propellers[i];
    points[i] = prop.evaluate(u, beta, r_prime, n, pa.rho, pa.nu);
    const double XP = (1.0 - prop.params().t_P) * points[i].thrust;
    prop_loads.X += XP;
    prop_loads.N -= prop.params().y * XP;
    thrust += points[i].thrust;
  }
  for (const MmgRudder &rudder : ship_.rudders) {
    const auto k = static_cast<std::size_t>(rudder.params().propeller);
    const RudderPoint rp =
        rudder.evaluate(delta, U, beta, r_prime, points[k], ship_.propellers[k].params().D, pa);
    rudder_loads += rp.loads;
  }
  const double X = hull.X + prop_loads.X + rudder_loads.X;
  const double Y = hull.Y + prop_loads.Y + rudder_loads.Y;
  const double N = hull.N + prop_loads.N + rudder_loads.N;
  const double xG = pa.x_G;
  Eigen::Vector4d f;
  f[0] = X + (m_ + my_) * v * r + xG * m_ * r * r;
  f[1] = Y - (m_ + mx_) * u * r;
  f[2] = N - xG * m_ * u * r;
  f[3] = has_roll() ? hull.K + rudder_loads.K + m_ * zg_ * u * r - restoring_ * std::sin(y[iphi]) -
                          roll_damping_ * y[ip]
                    : 0.0;
  const Eigen::Vector4d acc = inverse_mass_ * f;
  const double c = std::cos(psi), s = std::sin(psi);
  dydt[ix] = u * c - v * s;
  dydt[iy] = u * s + v * c;
  dydt[ipsi] = r;
  dydt[iu] = acc[0];
  dydt[iv] = acc[1];
  dydt[ir] = acc[2];
  dydt[iphi] = has_roll() ? y[ip] : 0.0;
  dydt[ip] = has_roll() ? acc[3] : 0.0;
  dydt[is] = U;
  if (out) {
    out->hull = hull;
    out->rudder = rudder_loads;
    out->propeller = prop_loads;
    out->thrust = thrust;
    out->U = U;
    out->beta = beta;
  }
}

double ShipModel::straight_surge_force(double U, double n) const {
  State y = State::Zero();
  y[iu] = U;
  State dydt;
  LoadBreakdown loads;
  derivative(y, 0.0, n, U, dydt, &loads);
  return loads.hull.X + loads.rudder.X + loads.propeller.X;
}

double ShipModel::self_propulsion_rpm(double U) const {
  if (!(U > 0.0)) {
    throw InputError("self-propulsion point needs a positive approach speed");
  }
  double lo = 0.0, f_lo = straight_surge_force(U, 0.0);
  if (f_lo >= 0.0) {
    throw RunError("no self-propulsion point: the ship has no resistance at zero rpm");
  }
  double hi = U / ship_.propellers.front().params().D, f_hi = straight_surge_force(U, hi);
  while (f_hi <= 0.0) {
    lo = hi, f_lo = f_hi;
    hi *= 2.0;
    if (hi > 1000.0) {
      throw RunError("no self-propulsion point below 1000 rev/s: thrust cannot balance the "
                     "resistance at the approach speed");
    }
    f_hi = straight_surge_force(U, hi);
  }
  // Illinois false position on the bracket [lo, hi].
  int side = 0;
  for (int it = 0; it < 200 && hi - lo > 1e-14 * hi; ++it) {
    const double mid = (lo * f_hi - hi * f_lo) / (f_hi - f_lo);
    const double f_mid = straight_surge_force(U, mid);
    if (f_mid == 0.0) {
      return mid;
    }
    if ((f_mid < 0.0) == (f_lo < 0.0)) {
      lo = mid, f_lo = f_mid;
      if (side == -1) {
        f_hi *= 0.5;
      }
      side = -1;
    } else {
      hi = mid, f_hi = f_mid;
      if (side == 1) {
        f_lo *= 0.5;
      }
      side = 1;
    }
  }
  return 0.5 * (lo + hi);
}

} // namespace vtank::maneuver
