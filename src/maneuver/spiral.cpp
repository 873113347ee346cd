#include "vtank/maneuver/spiral.hpp"

#include "vtank/core/error.hpp"
#include "vtank/core/units.hpp"

#include <Eigen/LU>

#include <cmath>

namespace vtank::maneuver {
namespace {

using units::rad_to_deg;

class SpiralController final : public Controller {
public:
  SpiralController(const std::vector<double> &angles, double hold, ManeuverResult &res, double L)
      : angles_(angles), hold_(hold), res_(res), L_(L) {}
  void start(Simulation &sim) override {
    sim.order_rudder(angles_[0]);
    sim.record("rudder_order");
  }
  void on_event(Simulation &, int, const EventRecord &) override {}
  [[nodiscard]] double next_time(double) const override { return hold_ * double(k_ + 1); }
  void on_time(Simulation &sim, double t) override {
    const State &y = sim.y();
    const double U = std::hypot(y[iu], y[iv]);
    const State dydt = sim.derivative();
    // Steady when the yaw acceleration is below 1e-4 in r′ per L/U.
    const bool steady = std::abs(dydt[ir]) * L_ * L_ / (U * U) < 1e-4;
    res_.table_rows.push_back({rad_to_deg(angles_[k_]), y[ir] * L_ / U, rad_to_deg(y[ir]), U,
                               rad_to_deg(std::atan2(-y[iv], y[iu])), steady ? 1.0 : 0.0, t});
    ++k_;
    if (k_ == angles_.size()) {
      sim.stop();
      return;
    }
    sim.order_rudder(angles_[k_]);
    sim.record("rudder_order");
  }

private:
  const std::vector<double> &angles_;
  double hold_;
  ManeuverResult &res_;
  double L_;
  std::size_t k_ = 0;
};

/// Rudder angle (deg) where column r′ changes sign between consecutive rows [begin, end).
std::optional<double> sign_change(const std::vector<std::vector<double>> &rows, std::size_t begin,
                                  std::size_t end) {
  for (std::size_t i = begin; i + 1 < end; ++i) {
    const double a = rows[i][1], b = rows[i + 1][1];
    if ((a > 0.0) != (b > 0.0)) {
      return rows[i][0] + (rows[i + 1][0] - rows[i][0]) * a / (a - b);
    }
  }
  return std::nullopt;
}

} // namespace

Spiral::Spiral(SpiralParams params) : p_(std::move(params)) {
  if (p_.rudder_angles.empty()) {
    throw InputError("spiral '" + p_.common.name + "': rudder_angles must not be empty");
  }
  if (p_.hold_time < 0.0) {
    throw InputError("spiral '" + p_.common.name + "': hold_time must be >= 0");
  }
}

ManeuverResult Spiral::run(const Ship &ship, const SimulationOptions &options) const {
  const Approach ap = make_approach(ship, p_.common);
  const double L = ship.particulars.L;
  const double hold = p_.hold_time > 0.0 ? p_.hold_time : 60.0 * L / ap.U0;
  SimulationOptions opt = options;
  opt.max_time = std::max(opt.max_time, hold * double(p_.rudder_angles.size() + 1));
  Simulation sim(ap.model, opt, ap.U0, ap.n0);
  ManeuverResult table;
  SpiralController controller(p_.rudder_angles, hold, table, L);
  sim.run(controller);
  std::vector<double> deg;
  for (double a : p_.rudder_angles) {
    deg.push_back(rad_to_deg(a));
  }
  ManeuverResult res =
      make_result(*this, ap, sim, {{"rudder_angles_deg", deg}, {"hold_time_s", hold}});
  res.table_columns = {"delta_deg", "r_prime", "r_degps", "U_mps", "beta_deg", "steady", "t_s"};
  res.table_rows = std::move(table.table_rows);
  // Hysteresis: split the sequence at its minimum angle into descending and ascending parts.
  std::size_t i_min = 0;
  for (std::size_t i = 0; i < p_.rudder_angles.size(); ++i) {
    if (p_.rudder_angles[i] < p_.rudder_angles[i_min]) {
      i_min = i;
    }
  }
  const auto down = sign_change(res.table_rows, 0, i_min + 1);
  const auto up = sign_change(res.table_rows, i_min, res.table_rows.size());
  if (down && up) {
    res.add("loop_width_deg", std::abs(*down - *up));
  }
  long n_steady = 0;
  for (const auto &row : res.table_rows) {
    n_steady += row[5] > 0.0 ? 1 : 0;
  }
  res.add("steady_points", double(n_steady));
  res.add("approach_rpm", ap.n0 * 60.0);
  return res;
}

SteadyTurn solve_steady_turn(const ShipModel &model, double r_prime, double n, double U0,
                             SteadyTurn guess) {
  const double L = model.ship().particulars.L;
  const auto residual = [&](const Eigen::Vector3d &z) {
    State y = State::Zero();
    y[iu] = z[1];
    y[iv] = z[2];
    y[ir] = r_prime * std::hypot(z[1], z[2]) / L;
    State dydt;
    model.derivative(y, z[0], n, U0, dydt);
    // Scaled to r′ and u/U0 per L/U0.
    return Eigen::Vector3d(dydt[iu] * L / (U0 * U0), dydt[iv] * L / (U0 * U0),
                           dydt[ir] * L * L / (U0 * U0));
  };
  Eigen::Vector3d z(guess.delta, guess.u, guess.v);
  for (int it = 0; it < 50; ++it) {
    const Eigen::Vector3d f = residual(z);
    if (f.norm() < 1e-13) {
      return {z[0], z[1], z[2]};
    }
    Eigen::Matrix3d J;
    const double scales[3] = {1e-6, 1e-6 * U0, 1e-6 * U0};
    for (int j = 0; j < 3; ++j) {
      Eigen::Vector3d zp = z, zm = z;
      zp[j] += scales[j];
      zm[j] -= scales[j];
      J.col(j) = (residual(zp) - residual(zm)) / (2.0 * scales[j]);
    }
    Eigen::Vector3d dz = J.partialPivLu().solve(-f);
    // Damped: the rudder angle step is limited to 5 degrees.
    const double lim = units::deg_to_rad(5.0);
    if (std::abs(dz[0]) > lim) {
      dz *= lim / std::abs(dz[0]);
    }
    z += dz;
  }
  throw RunError("reverse spiral: no steady turn found for r' = " + std::to_string(r_prime));
}

ReverseSpiral::ReverseSpiral(ReverseSpiralParams params) : p_(std::move(params)) {
  if (p_.r_prime.empty()) {
    throw InputError("reverse_spiral '" + p_.common.name + "': r_prime must not be empty");
  }
  for (std::size_t i = 1; i < p_.r_prime.size(); ++i) {
    if (!(p_.r_prime[i] > p_.r_prime[i - 1])) {
      throw InputError("reverse_spiral '" + p_.common.name + "': r_prime must be ascending");
    }
  }
}

ManeuverResult ReverseSpiral::run(const Ship &ship, const SimulationOptions &options) const {
  const Approach ap = make_approach(ship, p_.common);
  Simulation sim(ap.model, options, ap.U0, ap.n0);
  ManeuverResult res = make_result(*this, ap, sim, {{"r_prime", p_.r_prime}});
  res.table_columns = {"r_prime", "delta_deg", "U_mps", "beta_deg"};
  // Continuation from the straight approach outwards on both sides of r′ = 0.
  std::vector<std::vector<double>> rows(p_.r_prime.size());
  std::size_t i0 = 0;
  for (std::size_t i = 0; i < p_.r_prime.size(); ++i) {
    if (std::abs(p_.r_prime[i]) < std::abs(p_.r_prime[i0])) {
      i0 = i;
    }
  }
  const auto solve_from = [&](SteadyTurn guess, std::size_t i) {
    const SteadyTurn s = solve_steady_turn(ap.model, p_.r_prime[i], ap.n0, ap.U0, guess);
    rows[i] = {p_.r_prime[i], rad_to_deg(s.delta), std::hypot(s.u, s.v),
               rad_to_deg(std::atan2(-s.v, s.u))};
    return s;
  };
  const SteadyTurn start = solve_from({0.0, ap.U0, 0.0}, i0);
  SteadyTurn g = start;
  for (std::size_t i = i0 + 1; i < p_.r_prime.size(); ++i) {
    g = solve_from(g, i);
  }
  g = start;
  for (std::size_t i = i0; i-- > 0;) {
    g = solve_from(g, i);
  }
  res.table_rows = rows;
  // Unstable branch: local extremes of δ(r′).
  double d_max = -1e300, d_min = 1e300;
  bool unstable = false;
  for (std::size_t i = 0; i + 1 < rows.size(); ++i) {
    if (rows[i + 1][1] < rows[i][1]) {
      unstable = true;
      d_max = std::max(d_max, rows[i][1]);
      d_min = std::min(d_min, rows[i + 1][1]);
    }
  }
  res.add("loop_width_deg", unstable ? d_max - d_min : 0.0);
  res.add("approach_rpm", ap.n0 * 60.0);
  return res;
}

} // namespace vtank::maneuver
