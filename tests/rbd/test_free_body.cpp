// Torque-free asymmetric body: invariants for RKMK4 and the predictor–corrector, and the
// intermediate-axis (Dzhanibekov) flip period vs the elliptic-integral solution.
#include "vtank/rbd/body_integrators.hpp"
#include "vtank/rbd/predictor_corrector.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace vtank::rbd {
namespace {

MassProperties asymmetric_body() {
  MassProperties m;
  m.mass = 2.0;
  m.inertia_cg = Vec3(1.0, 2.0, 3.0).asDiagonal();
  return m;
}

BodyState spinning(const Vec3 &omega) {
  BodyState s;
  s.pose.orientation = quaternion_from_euler({0.3, -0.2, 0.7});
  s.velocity << 0.5, -0.1, 0.2, omega.x(), omega.y(), omega.z();
  return s;
}

struct Invariants {
  double energy;
  Vec3 angular_momentum;
  Vec3 linear_momentum;
};

Invariants invariants(const RigidBody &body, const BodyState &s) {
  return {body.kinetic_energy(s), body.angular_momentum_earth(s),
          body.mass_properties().mass * (s.pose.orientation * Vec3(s.velocity.head<3>()))};
}

TEST(FreeBody, Rk4ConservesEnergyAndAngularMomentumOver1e5Steps) {
  const RigidBody body(asymmetric_body());
  BodyRk4 rk(body);
  const BodyState s0 = spinning(Vec3(0.4, 0.9, -0.6));
  rk.reset(0.0, s0);
  const Invariants i0 = invariants(body, s0);
  double energy_drift = 0.0, momentum_drift = 0.0, linear_drift = 0.0;
  for (int n = 0; n < 100000; ++n) {
    rk.step(1e-3);
    if (n % 100 == 99) {
      const Invariants i = invariants(body, rk.y());
      energy_drift = std::max(energy_drift, std::abs(i.energy / i0.energy - 1.0));
      momentum_drift = std::max(momentum_drift, (i.angular_momentum - i0.angular_momentum).norm() /
                                                    i0.angular_momentum.norm());
      linear_drift = std::max(linear_drift, (i.linear_momentum - i0.linear_momentum).norm() /
                                                i0.linear_momentum.norm());
    }
  }
  EXPECT_LT(energy_drift, 1e-10);
  EXPECT_LT(momentum_drift, 1e-10);
  EXPECT_LT(linear_drift, 1e-10);
  std::printf("RKMK4 1e5 steps h=1e-3: energy drift %.2e, |H| drift %.2e\n", energy_drift,
              momentum_drift);
}

TEST(FreeBody, PredictorCorrectorKeepsEnergyBounded) {
  // Trapezoidal rule: no secular drift, an O(dt^2) bounded oscillation of the invariants.
  const RigidBody body(asymmetric_body());
  CouplingOptions options;
  options.velocity_tolerance = options.angular_tolerance = 1e-13;
  PredictorCorrector pc(body, options);
  const BodyState s0 = spinning(Vec3(0.4, 0.9, -0.6));
  pc.reset(0.0, s0);
  const Invariants i0 = invariants(body, s0);
  std::vector<double> energy_error, momentum_error;
  for (int n = 0; n < 100000; ++n) {
    pc.predict(1e-3);
    for (int i = 0; i < 30 && !pc.converged(); ++i)
      pc.correct();
    ASSERT_TRUE(pc.converged());
    pc.accept();
    if (n % 50 == 49) {
      const Invariants i = invariants(body, pc.state());
      energy_error.push_back(std::abs(i.energy / i0.energy - 1.0));
      momentum_error.push_back((i.angular_momentum - i0.angular_momentum).norm() /
                               i0.angular_momentum.norm());
    }
  }
  const auto quarter = energy_error.size() / 4;
  const double first = *std::max_element(energy_error.begin(), energy_error.begin() + quarter);
  const double last = *std::max_element(energy_error.end() - quarter, energy_error.end());
  const double max_momentum = *std::max_element(momentum_error.begin(), momentum_error.end());
  std::printf("PC 1e5 steps dt=1e-3: energy error first quarter %.2e, last quarter %.2e, |H| "
              "%.2e\n",
              first, last, max_momentum);
  EXPECT_LT(first, 1e-6);
  EXPECT_LT(last, 2.0 * first); // bounded: no growth over the run
  EXPECT_LT(max_momentum, 1e-3);
}

TEST(FreeBody, IntermediateAxisFlipPeriodMatchesEllipticIntegral) {
  // Landau & Lifshitz, Mechanics, sec. 37: for L^2 > 2 E I2, omega_2 ~ sn(tau, k) with
  // tau = t sqrt((I3 - I2)(L^2 - 2 E I1)/(I1 I2 I3)); period 4 K(k) in tau.
  const MassProperties m = asymmetric_body();
  const RigidBody body(m);
  const double i1 = 1.0, i2 = 2.0, i3 = 3.0;
  const Vec3 omega0(0.01, 1.0, 0.01);
  const double two_e =
      i1 * omega0.x() * omega0.x() + i2 * omega0.y() * omega0.y() + i3 * omega0.z() * omega0.z();
  const double l2 =
      std::pow(i1 * omega0.x(), 2) + std::pow(i2 * omega0.y(), 2) + std::pow(i3 * omega0.z(), 2);
  ASSERT_GT(l2, two_e * i2);
  const double k2 = (i2 - i1) * (i3 * two_e - l2) / ((i3 - i2) * (l2 - i1 * two_e));
  const double rate = std::sqrt((i3 - i2) * (l2 - i1 * two_e) / (i1 * i2 * i3));
  const double period = 4.0 * std::comp_ellint_1(std::sqrt(k2)) / rate;

  AdaptiveOptions options;
  options.rtol = 1e-11;
  options.atol = 1e-11;
  BodyDopri5 dp(body, options);
  BodyState s0;
  s0.velocity.tail<3>() = omega0;
  dp.reset(0.0, s0);
  auto omega_y = [](double, const BodyState &s) { return s.velocity(4); };
  std::vector<double> crossings;
  while (dp.step(3.2 * period))
    if (auto t = locate_event(dp, omega_y, +1, 1e-12))
      crossings.push_back(*t);
  ASSERT_GE(crossings.size(), 3u);
  const double measured = (crossings.back() - crossings.front()) / (crossings.size() - 1);
  std::printf("flip period: measured %.10f s, analytic %.10f s, rel. error %.2e\n", measured,
              period, measured / period - 1.0);
  EXPECT_NEAR(measured / period, 1.0, 1e-3);
  EXPECT_NEAR(measured / period, 1.0, 1e-8); // what the integrator achieves at rtol 1e-11
}

} // namespace
} // namespace vtank::rbd
