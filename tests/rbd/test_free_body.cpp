// Torque-free asymmetric body: invariants for RKMK4 and the predictor–corrector, and the
// intermediate-axis (Dzhanibekov) flip period vs the elliptic-integral solution. The same
// invariant checks over 10^5 steps run under label slow (slow_free_body.cpp).
#include "free_body_cases.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace vtank::rbd {
namespace {

using cases::asymmetric_body;

TEST(FreeBody, Rk4ConservesEnergyAndAngularMomentumOver1e4Steps) {
  cases::check_rk4_invariants(10000);
}

TEST(FreeBody, PredictorCorrectorKeepsEnergyBoundedOver1e4Steps) {
  cases::check_predictor_corrector_bounded(10000);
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
