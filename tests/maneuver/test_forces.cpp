// Hand-checked force evaluation: the MMG formulas are written out again here, independently of
// src/maneuver, straight from Yasukawa & Yoshimura (2015), eqs. 5-23.
#include "kvlcc2_fixture.hpp"
#include "vtank/maneuver/ship_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace vtank::maneuver {
namespace {

struct Reference {
  double X, Y, N, XH, YH, NH, XR, YR, NR, XP;
};

// KVLCC2 L7 evaluated by hand at u, v_m, r, delta, n (rho = 1000).
Reference reference(double u, double vm, double r, double delta, double n) {
  const double rho = 1000, L = 7.0, d = 0.46;
  const double U = std::sqrt(u * u + vm * vm);
  const double beta = std::atan(-vm / u); // eq. 2 (u > 0 here)
  const double vp = vm / U, rp = r * L / U;
  // Hull, eq. 7-9.
  const double XHp =
      -0.022 - 0.040 * vp * vp + 0.002 * vp * rp + 0.011 * rp * rp + 0.771 * std::pow(vp, 4);
  const double YHp = -0.315 * vp + 0.083 * rp - 1.607 * std::pow(vp, 3) + 0.379 * vp * vp * rp -
                     0.391 * vp * rp * rp + 0.008 * std::pow(rp, 3);
  const double NHp = -0.137 * vp - 0.049 * rp - 0.030 * std::pow(vp, 3) - 0.294 * vp * vp * rp +
                     0.055 * vp * rp * rp - 0.013 * std::pow(rp, 3);
  const double q = 0.5 * rho * L * d * U * U;
  Reference out{};
  out.XH = q * XHp;
  out.YH = q * YHp;
  out.NH = q * L * NHp;
  // Propeller, eq. 10-13 with the MMG standard wake change.
  const double D = 0.216;
  const double betaP = beta - (-0.48) * rp;
  const double C2 = betaP > 0 ? 1.6 : 1.1;
  const double wP =
      1.0 - (1.0 - 0.40) * (1.0 + (1.0 - std::exp(-2.0 * std::abs(betaP))) * (C2 - 1.0));
  const double JP = u * (1.0 - wP) / (n * D);
  const double KT = 0.2931 - 0.2753 * JP - 0.1385 * JP * JP;
  out.XP = (1.0 - 0.22) * rho * n * n * std::pow(D, 4) * KT;
  // Rudder, eq. 14-23.
  const double eta = D / 0.345;
  const double uR =
      1.09 * u * (1.0 - wP) *
      std::sqrt(
          eta *
              std::pow(1.0 + 0.5 * (std::sqrt(1.0 + 8.0 * KT / (std::numbers::pi * JP * JP)) - 1.0),
                       2) +
          (1.0 - eta));
  const double betaR = beta - (-0.710) * rp;
  const double gammaR = betaR < 0 ? 0.395 : 0.640;
  const double vR = U * gammaR * betaR;
  const double alphaR = delta - std::atan(vR / uR);
  const double FN = 0.5 * rho * 0.0539 * (uR * uR + vR * vR) * 2.747 * std::sin(alphaR);
  out.XR = -(1.0 - 0.387) * FN * std::sin(delta);
  out.YR = -(1.0 + 0.312) * FN * std::cos(delta);
  out.NR = -(-0.5 * L + 0.312 * (-0.464 * L)) * FN * std::cos(delta);
  out.X = out.XH + out.XR + out.XP;
  out.Y = out.YH + out.YR;
  out.N = out.NH + out.NR;
  return out;
}

class ForceCheck : public ::testing::TestWithParam<std::array<double, 5>> {};

TEST_P(ForceCheck, MatchesIndependentMmgEvaluation) {
  const auto [u, v, r, delta_deg, n] = GetParam();
  const ShipModel model(testing::kvlcc2_l7());
  State y = State::Zero();
  y[iu] = u, y[iv] = v, y[ir] = r;
  State dydt;
  LoadBreakdown loads;
  const double delta = delta_deg * std::numbers::pi / 180.0;
  model.derivative(y, delta, n, 1.179, dydt, &loads);
  const Reference ref = reference(u, v, r, delta, n);
  const auto close = [](double a, double b) {
    return std::abs(a - b) <= 1e-12 * (1.0 + std::abs(b));
  };
  EXPECT_TRUE(close(loads.hull.X, ref.XH)) << loads.hull.X << " vs " << ref.XH;
  EXPECT_TRUE(close(loads.hull.Y, ref.YH)) << loads.hull.Y << " vs " << ref.YH;
  EXPECT_TRUE(close(loads.hull.N, ref.NH)) << loads.hull.N << " vs " << ref.NH;
  EXPECT_TRUE(close(loads.propeller.X, ref.XP)) << loads.propeller.X << " vs " << ref.XP;
  EXPECT_TRUE(close(loads.rudder.X, ref.XR)) << loads.rudder.X << " vs " << ref.XR;
  EXPECT_TRUE(close(loads.rudder.Y, ref.YR)) << loads.rudder.Y << " vs " << ref.YR;
  EXPECT_TRUE(close(loads.rudder.N, ref.NR)) << loads.rudder.N << " vs " << ref.NR;

  // Accelerations from the MMG equations of motion (eq. 5) solved by hand (Cramer's rule).
  const double rho = 1000, L = 7.0, d = 0.46, m = rho * 3.27, xG = 0.25;
  const double ms = 0.5 * rho * L * L * d;
  const double mx = 0.022 * ms, my = 0.223 * ms, Jz = 0.011 * ms * L * L;
  const double IzG = m * std::pow(0.25 * L, 2);
  const double udot = (ref.X + (m + my) * v * r + xG * m * r * r) / (m + mx);
  const double a11 = m + my, a12 = xG * m, a22 = IzG + xG * xG * m + Jz;
  const double b1 = ref.Y - (m + mx) * u * r, b2 = ref.N - xG * m * u * r;
  const double det = a11 * a22 - a12 * a12;
  const double vdot = (b1 * a22 - a12 * b2) / det;
  const double rdot = (a11 * b2 - a12 * b1) / det;
  EXPECT_NEAR(dydt[iu], udot, 1e-12 * (1 + std::abs(udot)));
  EXPECT_NEAR(dydt[iv], vdot, 1e-12 * (1 + std::abs(vdot)));
  EXPECT_NEAR(dydt[ir], rdot, 1e-12 * (1 + std::abs(rdot)));
}

// States: straight, turning to starboard with drift (β > 0, β_R > 0 branch), port turn
// (β < 0), counter-rudder (α_R and β_R of opposite signs).
INSTANTIATE_TEST_SUITE_P(Kvlcc2, ForceCheck,
                         ::testing::Values(std::array<double, 5>{1.179, 0.0, 0.0, 0.0, 10.4},
                                           std::array<double, 5>{0.8, -0.12, 0.05, 35.0, 10.4},
                                           std::array<double, 5>{0.9, 0.08, -0.03, -20.0, 9.0},
                                           std::array<double, 5>{1.0, -0.05, 0.02, -10.0, 11.0}));

} // namespace
} // namespace vtank::maneuver
