// Heavy symmetric top on a spherical joint (translations of the pivot O restrained in earth
// axes, rotations free): steady precession rate vs Goldstein's analytic value.
#include "vtank/rbd/body_integrators.hpp"
#include "vtank/rbd/standard_loads.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>

namespace vtank::rbd {
namespace {

TEST(HeavyTop, SteadyPrecessionRateMatchesAnalytic) {
  const double m = 1.0, l = 0.05, i1_cg = 0.002, i3 = 0.004, spin = 40.0;
  const double tilt = 30.0 * std::numbers::pi / 180.0;
  MassProperties mp;
  mp.mass = m;
  mp.cg = Vec3(0.0, 0.0, l);
  mp.inertia_cg = Vec3(i1_cg, i1_cg, i3).asDiagonal();
  RigidBody body(mp, Constraint(TranslationAxes::earth, RotationAxes::body,
                                {false, false, false, true, true, true}));
  body.loads().add(std::make_unique<Gravity>(m, mp.cg));

  // Goldstein, Classical Mechanics (3rd ed.), eq. 5.75: m g l = Omega (I3 w3 - I1 Omega cos a),
  // I1 about the pivot, w3 the angular velocity along the axis; the slow root.
  const double i1 = i1_cg + m * l * l;
  const double g = units::g0;
  const double disc = std::pow(i3 * spin, 2) - 4.0 * i1 * std::cos(tilt) * m * g * l;
  ASSERT_GT(disc, 0.0);
  const double precession = (i3 * spin - std::sqrt(disc)) / (2.0 * i1 * std::cos(tilt));

  BodyState s0;
  s0.pose.orientation = Quat(Eigen::AngleAxisd(tilt, Vec3::UnitX()));
  const Mat3 r = s0.pose.rotation();
  // omega = Omega e_Z + psi_dot e3 with omega . e3 = w3.
  const Vec3 omega_body = r.transpose() * (precession * Vec3::UnitZ()) +
                          (spin - precession * std::cos(tilt)) * Vec3::UnitZ();
  s0.velocity.tail<3>() = omega_body;

  AdaptiveOptions options;
  options.rtol = options.atol = 1e-10;
  BodyDopri5 dp(body, options);
  dp.reset(0.0, s0);
  auto axis = [](const BodyState &s) { return Vec3(s.pose.orientation * Vec3::UnitZ()); };
  double azimuth = std::atan2(axis(s0).y(), axis(s0).x()), unwrapped = 0.0;
  double max_tilt_error = 0.0;
  const double t_end = 2.0 * std::numbers::pi / precession; // one precession period
  while (dp.step(t_end)) {
    const Vec3 e3 = axis(dp.y());
    const double a = std::atan2(e3.y(), e3.x());
    double d = a - azimuth;
    d -= 2.0 * std::numbers::pi * std::round(d / (2.0 * std::numbers::pi));
    unwrapped += d;
    azimuth = a;
    max_tilt_error = std::max(max_tilt_error, std::abs(std::acos(e3.z()) - tilt));
    EXPECT_LT(dp.y().pose.position.norm(), 1e-15); // the pivot does not move
  }
  const double measured = unwrapped / t_end;
  std::printf("top precession: measured %.10f rad/s, analytic %.10f rad/s, rel. error %.2e\n",
              measured, precession, measured / precession - 1.0);
  EXPECT_NEAR(measured / precession, 1.0, 1e-3);
  EXPECT_NEAR(measured / precession, 1.0, 1e-7);
  EXPECT_LT(max_tilt_error, 1e-7);
  // The pivot carries the weight (no vertical acceleration of the CG in steady precession).
  const Dynamics d = body.evaluate(dp.t(), dp.y());
  const Vec3 reaction_earth = dp.y().pose.orientation * Vec3(d.reaction.head<3>());
  EXPECT_NEAR(reaction_earth.z(), m * g, 1e-6 * m * g);
  // ... and the horizontal centripetal force of the CG circling at radius l sin(a).
  EXPECT_NEAR(std::hypot(reaction_earth.x(), reaction_earth.y()),
              m * precession * precession * l * std::sin(tilt), 1e-6);
}

} // namespace
} // namespace vtank::rbd
