// Independent-coordinate constraints: kinematics, reactions of restrained and prescribed
// bodies, the planar pendulum and a semi-captive ("free to heave and pitch") body.
#include "vtank/rbd/body_integrators.hpp"
#include "vtank/rbd/standard_loads.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

namespace vtank::rbd {
namespace {

constexpr double pi = std::numbers::pi;
constexpr std::array<bool, 6> all_fixed{false, false, false, false, false, false};

TEST(Constraint, RateOfGMatchesDifferentiationAlongTheMotion) {
  Pose pose;
  pose.position = Vec3(1.0, -2.0, 0.5);
  pose.orientation = quaternion_from_euler({0.3, -0.4, 2.0});
  Vec6 w;
  w << 0.7, -0.3, 0.2, 0.4, -0.6, 0.9;
  for (auto t_axes : {TranslationAxes::body, TranslationAxes::earth, TranslationAxes::horizontal})
    for (auto r_axes : {RotationAxes::body, RotationAxes::euler}) {
      const Constraint c(t_axes, r_axes, {true, true, false, true, true, true});
      const Vec6 nu = c.quasi_to_body(pose) * w;
      EXPECT_LT((c.quasi_velocity(pose, nu) - w).norm(), 1e-14);
      const double eps = 1e-6;
      auto moved = [&](double s) {
        return pose.plus(s * (pose.orientation * Vec3(nu.head<3>())), s * Vec3(nu.tail<3>()));
      };
      const Vec6 numeric =
          (c.quasi_to_body(moved(eps)) * w - c.quasi_to_body(moved(-eps)) * w) / (2.0 * eps);
      EXPECT_LT((c.quasi_to_body_rate(pose, w) - numeric).norm(), 1e-8);
    }
}

TEST(Constraint, RestrainingRotationsNeedsEulerRates) {
  EXPECT_THROW(
      Constraint(TranslationAxes::earth, RotationAxes::body, {true, true, true, false, true, true}),
      InputError);
  EXPECT_THROW(Constraint::prescribed(TranslationAxes::earth, nullptr), InputError);
}

TEST(Constraint, FullyRestrainedBodyReactionsEqualAppliedLoadsExactly) {
  MassProperties mp = MassProperties::box(120.0, 2.0, 0.6, 0.5, Vec3(0.1, 0.02, -0.05));
  mp.added_mass.diagonal() << 10.0, 40.0, 60.0, 2.0, 9.0, 8.0;
  RigidBody body(mp, Constraint::fixed());
  body.loads().add(std::make_unique<Gravity>(mp.mass, mp.cg));
  body.loads().add(std::make_unique<Buoyancy>(0.1, Vec3(0.05, 0.0, 0.1)));
  body.loads().add(std::make_unique<FunctionLoad>("towing", [](double t, const BodyState &) {
    return Wrench{Vec3(-30.0 - t, 12.0, 4.0), Vec3(1.0, -2.0, 3.0), Vec3(5.0, 1.0, -0.3),
                  Frame::earth};
  }));
  BodyState s;
  s.pose.position = Vec3(5.0, 0.5, -0.1);
  s.pose.orientation = quaternion_from_euler({0.05, 0.02, 0.3});
  for (double t : {0.0, 1.5}) {
    const Dynamics d = body.evaluate(t, s);
    for (int k = 0; k < 6; ++k) {
      EXPECT_EQ(d.reaction(k), -d.applied(k)); // bitwise: nothing moves
      EXPECT_EQ(d.acceleration(k), 0.0);
    }
    EXPECT_GT(d.applied.norm(), 100.0);
  }
}

TEST(Constraint, PlanarPendulumPeriodAndTension) {
  // Pivot at O, CG a distance l below, free in pitch only: T = 4 sqrt(I_O/(m g l)) K(sin(a/2)).
  const double m = 3.0, l = 0.8, amplitude = 30.0 * pi / 180.0;
  const MassProperties mp = MassProperties::box(m, 0.2, 0.2, 0.3, Vec3(0.0, 0.0, -l));
  RigidBody body(mp, Constraint(TranslationAxes::earth, RotationAxes::euler,
                                {false, false, false, false, true, false}));
  body.loads().add(std::make_unique<Gravity>(m, mp.cg));
  const double i_o = mp.inertia_origin()(1, 1);
  const double period =
      4.0 * std::sqrt(i_o / (m * units::g0 * l)) * std::comp_ellint_1(std::sin(0.5 * amplitude));

  AdaptiveOptions options;
  options.rtol = options.atol = 1e-12;
  BodyDopri5 dp(body, options);
  BodyState s0;
  s0.pose.orientation = quaternion_from_euler({0.0, amplitude, 0.0});
  dp.reset(0.0, s0);
  auto pitch = [](double, const BodyState &s) { return s.pose.euler().pitch; };
  std::vector<double> crossings;
  while (dp.step(2.1 * period)) {
    if (auto t = locate_event(dp, pitch, 0, 1e-13)) {
      crossings.push_back(*t);
      // At the bottom the pivot carries weight plus centripetal force: m g + m l thetadot^2.
      const BodyState bottom = dp.dense(*t);
      const double rate = bottom.velocity(4);
      const Dynamics d = body.evaluate(*t, bottom);
      EXPECT_NEAR(d.reaction(2) / (m * units::g0 + m * l * rate * rate), 1.0, 1e-9);
      EXPECT_NEAR(d.reaction(0), 0.0, 1e-8);
      EXPECT_NEAR(std::abs(rate),
                  std::sqrt(2.0 * m * units::g0 * l * (1.0 - std::cos(amplitude)) / i_o), 1e-9);
    }
  }
  ASSERT_EQ(crossings.size(), 4u); // T/4, 3T/4, 5T/4, 7T/4
  const double measured = crossings[2] - crossings[0];
  std::printf("pendulum period: measured %.10f s, analytic %.10f s, rel. error %.2e\n", measured,
              period, measured / period - 1.0);
  EXPECT_NEAR(measured / period, 1.0, 1e-9);
  EXPECT_NEAR(crossings[0] / (0.25 * period), 1.0, 1e-9);
}

TEST(Constraint, CircularMotionReactionsAreTheCentripetalForces) {
  const double m = 50.0, x_g = 0.15, speed = 1.2, drift = 0.1, r = 0.3;
  MassProperties mp = MassProperties::box(m, 3.0, 0.5, 0.4, Vec3(x_g, 0.0, 0.0));
  const double mx = 4.0, my = 30.0, jz = 20.0;
  mp.added_mass.diagonal() << mx, my, 0.0, 0.0, 0.0, jz;
  for (const bool munk : {true, false}) {
    mp.munk_moment = munk;
    auto motion = std::make_shared<ConstantVelocity>(circular_motion(speed, drift, r));
    const RigidBody body(mp, Constraint::prescribed(TranslationAxes::horizontal, motion));
    BodyRk4 rk(body);
    BodyState s0;
    s0.pose.orientation = quaternion_from_euler({0.0, 0.0, 0.4});
    rk.reset(0.0, s0);
    const double u = speed * std::cos(drift), v = speed * std::sin(drift);
    const int n = 1000;
    const double h = 2.0 * pi / r / n; // one full circle
    double max_radius_error = 0.0;
    // Centre of the circle of O: to the left of the velocity (r > 0 turns to port).
    const Vec3 velocity_earth = s0.pose.orientation * Vec3(u, v, 0.0);
    const Vec3 centre = Vec3::UnitZ().cross(velocity_earth) / r;
    for (int i = 0; i < n; ++i) {
      rk.step(h);
      if (i % 10 != 0)
        continue;
      const Dynamics d = body.evaluate(rk.t(), rk.y());
      // Kirchhoff: tau_R = N(nu) = [omega x P; omega x H + v x P] for steady body velocities.
      EXPECT_NEAR(d.reaction(0), -(m + my) * v * r - m * x_g * r * r, 1e-9);
      EXPECT_NEAR(d.reaction(1), (m + mx) * u * r, 1e-9);
      EXPECT_NEAR(d.reaction(5), m * x_g * u * r + (munk ? (my - mx) * u * v : 0.0), 1e-9);
      EXPECT_NEAR(d.reaction(2), 0.0, 1e-9);
      max_radius_error =
          std::max(max_radius_error, std::abs((rk.y().pose.position - centre).norm() - speed / r));
    }
    EXPECT_LT(max_radius_error, 1e-9);
    EXPECT_LT((rk.y().pose.position - s0.pose.position).norm(), 1e-9); // back at the start
  }
  // Without added mass, offset or drift: m U^2 / R towards the centre.
  const MassProperties plain = MassProperties::box(m, 3.0, 0.5, 0.4);
  const RigidBody body(plain, Constraint::prescribed(TranslationAxes::horizontal,
                                                     std::make_shared<ConstantVelocity>(
                                                         circular_motion(speed, 0.0, r))));
  const Dynamics d = body.evaluate(0.0, body.consistent_state(0.0, Pose{}, Vec6::Zero()));
  EXPECT_NEAR(d.reaction(1), m * speed * speed / (speed / r), 1e-12);
}

TEST(Constraint, PureSwayAndForcedHeaveReactions) {
  const double m = 20.0, a33 = 8.0, k = 500.0, b = 15.0;
  MassProperties mp = MassProperties::box(m, 1.5, 0.4, 0.3);
  mp.added_mass(2, 2) = a33;
  const double amplitude = 0.05, omega = 2.5, speed = 1.0;
  // Pure sway at speed: reaction Y = m y'' (no loads).
  {
    const RigidBody body(mp, Constraint::prescribed(TranslationAxes::earth,
                                                    std::make_shared<HarmonicMotion>(
                                                        pure_sway(speed, amplitude, omega))));
    BodyRk4 rk(body);
    rk.reset(0.0, BodyState{});
    for (int i = 0; i < 1000; ++i) {
      rk.step(0.005);
      if (i % 10 != 0)
        continue;
      const double t = rk.t();
      EXPECT_NEAR(rk.y().pose.position.y(), amplitude * std::sin(omega * t), 1e-10);
      EXPECT_NEAR(rk.y().pose.position.x(), speed * t, 1e-10);
      const Dynamics d = body.evaluate(t, rk.y());
      EXPECT_NEAR(d.reaction(1), -m * amplitude * omega * omega * std::sin(omega * t), 1e-9);
    }
  }
  // Forced heave against restoring and damping: reaction = (m + a33) z'' + b z' + k z.
  {
    RigidBody body(mp, Constraint::prescribed(
                           TranslationAxes::earth,
                           std::make_shared<HarmonicMotion>(forced_heave(amplitude, omega))));
    body.loads().add(std::make_unique<Gravity>(m, Vec3::Zero()));
    body.loads().add(std::make_unique<Buoyancy>(m / 1000.0, Vec3::Zero(), 1000.0));
    Mat3 c = Mat3::Zero();
    c(0, 0) = k;
    body.loads().add(std::make_unique<HydrostaticRestoring>(c, 0.0));
    Mat6 d6 = Mat6::Zero();
    d6(2, 2) = b;
    body.loads().add(std::make_unique<LinearDamping>(d6));
    BodyRk4 rk(body);
    rk.reset(0.0, BodyState{});
    for (int i = 0; i < 1000; ++i) {
      rk.step(0.005);
      if (i % 10 != 0)
        continue;
      const double t = rk.t();
      const double z = amplitude * std::sin(omega * t),
                   dz = amplitude * omega * std::cos(omega * t);
      const double ddz = -omega * omega * z;
      const Dynamics d = body.evaluate(t, rk.y());
      EXPECT_NEAR(d.reaction(2), (m + a33) * ddz + b * dz + k * z, 1e-7);
    }
  }
}

TEST(Constraint, PureYawAndForcedRollReactions) {
  const double m = 30.0, speed = 1.2, yaw_amplitude = 0.2, roll_amplitude = 0.15, omega = 1.3;
  const MassProperties mp = MassProperties::box(m, 2.0, 0.5, 0.4);
  const Mat3 inertia = mp.inertia_cg;
  // Pure yaw: u = U, v = 0, psi = psi_a sin(omega t): Y = m U r, N = I_z dr/dt.
  {
    const RigidBody body(mp, Constraint::prescribed(TranslationAxes::horizontal,
                                                    std::make_shared<HarmonicMotion>(
                                                        pure_yaw(speed, yaw_amplitude, omega))));
    BodyRk4 rk(body);
    rk.reset(0.0, BodyState{});
    for (int i = 0; i < 1000; ++i) {
      rk.step(0.005);
      if (i % 10 != 0)
        continue;
      const double t = rk.t();
      const double r = yaw_amplitude * omega * std::cos(omega * t);
      const double dr = -yaw_amplitude * omega * omega * std::sin(omega * t);
      EXPECT_NEAR(rk.y().pose.euler().yaw, yaw_amplitude * std::sin(omega * t), 1e-10);
      EXPECT_NEAR(rk.y().velocity(1), 0.0, 1e-12); // no drift along the path
      const Dynamics d = body.evaluate(t, rk.y());
      EXPECT_NEAR(d.reaction(1), m * speed * r, 1e-9);
      EXPECT_NEAR(d.reaction(5), inertia(2, 2) * dr, 1e-9);
    }
  }
  // Forced roll against linear restoring C44: K = I_x phi'' + C44 phi.
  {
    const double c44 = 400.0;
    RigidBody body(mp, Constraint::prescribed(
                           TranslationAxes::earth,
                           std::make_shared<HarmonicMotion>(forced_roll(roll_amplitude, omega))));
    Mat3 c = Mat3::Zero();
    c(1, 1) = c44;
    body.loads().add(std::make_unique<HydrostaticRestoring>(c, 0.0));
    BodyRk4 rk(body);
    rk.reset(0.0, BodyState{});
    for (int i = 0; i < 1000; ++i) {
      rk.step(0.005);
      if (i % 10 != 0)
        continue;
      const double t = rk.t();
      const double phi = roll_amplitude * std::sin(omega * t);
      EXPECT_NEAR(rk.y().pose.euler().roll, phi, 1e-10);
      const Dynamics d = body.evaluate(t, rk.y());
      EXPECT_NEAR(d.reaction(3), -inertia(0, 0) * omega * omega * phi + c44 * phi, 1e-8);
    }
  }
}

TEST(Constraint, FreeToHeaveAndPitchOscillatesAtTheHeaveNaturalPeriod) {
  // Towed at constant speed in horizontal axes, heave and pitch free, other DOFs held.
  const double m = 40.0, a33 = 20.0, c33 = 2000.0, c55 = 900.0;
  MassProperties mp = MassProperties::box(m, 2.0, 0.4, 0.3);
  mp.added_mass(2, 2) = a33;
  mp.munk_moment = false; // else the Munk moment -a33 u w couples pitch to heave
  Vec6 tow = Vec6::Zero();
  tow(0) = 1.5;
  RigidBody body(mp, Constraint(TranslationAxes::horizontal, RotationAxes::euler,
                                {false, false, true, false, true, false},
                                std::make_shared<ConstantVelocity>(tow)));
  body.loads().add(std::make_unique<Gravity>(m, Vec3::Zero()));
  body.loads().add(std::make_unique<Buoyancy>(m / 1000.0, Vec3::Zero(), 1000.0));
  Mat3 c = Mat3::Zero();
  c(0, 0) = c33;
  c(2, 2) = c55;
  body.loads().add(std::make_unique<HydrostaticRestoring>(c, 0.0));
  AdaptiveOptions options;
  options.rtol = options.atol = 1e-11;
  BodyDopri5 dp(body, options);
  BodyState s0;
  s0.pose.position.z() = 0.01;
  dp.reset(0.0, s0);
  auto heave = [](double, const BodyState &s) { return s.pose.position.z(); };
  std::vector<double> crossings;
  const double period = 2.0 * pi * std::sqrt((m + a33) / c33);
  while (dp.step(2.2 * period)) {
    if (auto t = locate_event(dp, heave, +1, 1e-13))
      crossings.push_back(*t);
    EXPECT_NEAR(dp.y().pose.position.y(), 0.0, 1e-12);
    EXPECT_NEAR(dp.y().pose.euler().pitch, 0.0, 1e-12); // not excited
  }
  ASSERT_GE(crossings.size(), 2u);
  EXPECT_NEAR((crossings[1] - crossings[0]) / period, 1.0, 1e-9);
  EXPECT_NEAR(dp.y().pose.position.x(), 1.5 * dp.t(), 1e-9);
}

} // namespace
} // namespace vtank::rbd
