// 4-DOF roll (free decay period, steady heel in a turn) and the four-quadrant crash stop.
#include "kvlcc2_fixture.hpp"
#include "vtank/maneuver/stopping.hpp"
#include "vtank/maneuver/turning_circle.hpp"
#include "vtank/rbd/ode.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace vtank::maneuver {
namespace {

Ship with_roll(double damping) {
  Ship s = testing::kvlcc2_l7();
  s.particulars.roll = Particulars::Roll{0.12, 0.05, 0.35, 0.0, damping};
  return s;
}

TEST(Roll, FreeDecayPeriodMatchesTheCoupledSwayRollFrequency) {
  const ShipModel model(with_roll(0.0));
  const auto &pa = model.ship().particulars;
  const double m = pa.mass(), zg = -0.05, my = pa.m_y_prime * pa.mass_scale();
  const double Ix = m * std::pow(0.35 * pa.B, 2) + m * zg * zg;
  const double Iz = pa.I_zG() + pa.x_G * pa.x_G * m + pa.J_z_prime * pa.mass_scale() * pa.L * pa.L;
  const double C = pa.rho * units::g0 * pa.displacement * 0.12;
  // Ship at rest: sway and yaw are free, so the effective roll inertia is the Schur complement
  // Ix − (m z_g)²/(m + m_y − (x_G m)²/I_z).
  const double sway = m + my - std::pow(pa.x_G * m, 2) / Iz;
  const double omega = std::sqrt(C / (Ix - m * zg * m * zg / sway));
  auto rhs = [&](double, const State &y, State &dydt) { model.derivative(y, 0.0, 0.0, 1.0, dydt); };
  rbd::AdaptiveOptions opt;
  opt.rtol = 1e-11, opt.atol = 1e-14;
  auto stepper = rbd::make_dormand_prince<State>(rhs, opt);
  State y0 = State::Zero();
  y0[iphi] = 1e-7; // small: the hull's quadratic sway drag at rest is of relative order φ0
  stepper.reset(0.0, y0);
  std::vector<double> crossings;
  while (crossings.size() < 5 && stepper.step(100.0)) {
    if (auto t = rbd::locate_event(
            stepper, [](double, const State &y) { return y[iphi]; }, 0, 1e-12)) {
      crossings.push_back(*t);
    }
  }
  ASSERT_EQ(crossings.size(), 5u);
  const double period = (crossings[4] - crossings[0]) / 2.0;
  EXPECT_NEAR(period, 2.0 * std::numbers::pi / omega, 1e-6 * period);
}

TEST(Roll, SteadyTurnHeelBalancesTheCentrifugalMoment) {
  TurningCircleParams p;
  p.common.name = "t";
  p.heading_change = units::deg_to_rad(2880.0);
  const Ship ship = with_roll(0.2);
  SimulationOptions tight; // φ ~ 1e-3 rad: atol must be well below 1e-9 for a 1e-6 check
  tight.rtol = tight.atol = 1e-13;
  const auto res = TurningCircle(p).run(ship, tight);
  const auto &y = res.samples.back().y;
  // Steady: C sin φ = m z_g u r (rudder z = 0, no hull roll moment): G above the waterline
  // heels the ship outwards (to port in a starboard turn).
  const double m = ship.particulars.mass();
  const double C = ship.particulars.rho * units::g0 * ship.particulars.displacement * 0.12;
  EXPECT_LT(y[iphi], 0.0);
  EXPECT_NEAR(std::sin(y[iphi]), m * -0.05 * y[iu] * y[ir] / C, 1e-6 * std::abs(y[iphi]));
}

// A four-quadrant table: first quadrant from the K_T polynomial, C_T* = 8K_T/(π(J² + (0.7π)²)),
// astern quadrants from an assumed smooth curve (test data only, not a real propeller).
std::shared_ptr<TableKt> four_quadrant() {
  std::vector<double> beta, ct, J, kt;
  for (int i = 0; i <= 72; ++i) {
    const double b = -std::numbers::pi + i * std::numbers::pi / 36.0;
    beta.push_back(b);
    const double Jb = 0.7 * std::numbers::pi * std::tan(b);
    if (b >= 0.0 && b < 0.35) {
      const double k = 0.2931 - 0.2753 * Jb - 0.1385 * Jb * Jb;
      ct.push_back(8.0 * k / (std::numbers::pi * (Jb * Jb + std::pow(0.7 * std::numbers::pi, 2))));
    } else {
      ct.push_back(0.1 * std::cos(b) - 0.05 + (b > 0 && b < 0.35 ? 0.0 : 0.0));
    }
  }
  for (int i = 0; i <= 10; ++i) {
    J.push_back(0.1 * i);
    kt.push_back(0.2931 - 0.2753 * J.back() - 0.1385 * J.back() * J.back());
  }
  return std::make_shared<TableKt>(J, kt, beta, ct);
}

TEST(Stopping, FourQuadrantCrashStopComesToRestOnTheOriginalCourse) {
  Ship ship = testing::kvlcc2_l7();
  PropellerParams pp = ship.propellers[0].params();
  pp.open_water = four_quadrant();
  ship.propellers = {Propeller(pp)};
  StoppingParams p;
  p.common.name = "stop";
  const auto res = Stopping(p).run(ship, {});
  EXPECT_NEAR(res.samples.back().y[iu], 0.0, 1e-9);
  // δ = 0, β = r = 0: no lateral force, the ship stays on its course.
  EXPECT_EQ(res.metric("lateral_deviation_m"), 0.0);
  // Track and head reach agree up to the last step, whose trial stages pass u = 0 where the
  // track rate |u| has a kink (error ~ step × tolerance, far below 1e-6 L).
  EXPECT_NEAR(res.metric("track_reach_m"), res.metric("head_reach_m"), 1e-5);
  ASSERT_EQ(res.imo.size(), 1u);
  // More astern power stops sooner.
  p.astern_rpm_ratio = -1.5;
  const auto harder = Stopping(p).run(ship, {});
  EXPECT_LT(harder.metric("track_reach_m"), res.metric("track_reach_m"));
  EXPECT_LT(harder.metric("time_to_stop_s"), res.metric("time_to_stop_s"));
}

} // namespace
} // namespace vtank::maneuver
