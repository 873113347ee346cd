// Body state on the manifold, mass properties, wrench transfer, load Jacobians, MMG conversions.
#include "vtank/core/error.hpp"
#include "vtank/rbd/mmg_convention.hpp"
#include "vtank/rbd/rigid_body.hpp"
#include "vtank/rbd/standard_loads.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

namespace vtank::rbd {
namespace {

TEST(Pose, PlusAndMinusAreInverseAndKeepUnitQuaternion) {
  Pose p;
  p.position = Vec3(1.0, 2.0, -3.0);
  p.orientation = quaternion_from_euler({0.2, -0.7, 2.9});
  Vec6 d;
  d << 0.1, -0.2, 0.3, 0.8, -1.1, 0.4;
  const Pose q = p.plus(d);
  EXPECT_NEAR(q.orientation.norm(), 1.0, 1e-15);
  EXPECT_LT((q.minus(p) - d).norm(), 1e-14);
  // The increment is in body axes: a body-x rotation leaves the body x axis fixed.
  const Pose r = p.plus(Vec3::Zero(), Vec3(0.5, 0.0, 0.0));
  EXPECT_LT((r.rotation().col(0) - p.rotation().col(0)).norm(), 1e-15);
  EXPECT_LT((p.point_to_earth(Vec3(1.0, 0.0, 0.0)) - p.position - p.rotation().col(0)).norm(),
            1e-15);
}

TEST(MassProperties, ParallelAxisEnergyAndValidation) {
  const MassProperties mp = MassProperties::box(12.0, 2.0, 1.0, 0.5, Vec3(0.3, -0.1, 0.2));
  EXPECT_NO_THROW(mp.validate());
  const Mat6 m = mp.rigid_body_matrix();
  EXPECT_LT((m - m.transpose()).norm(), 1e-14);
  // Kinetic energy = 1/2 m |v_G|^2 + 1/2 omega . I_G omega (Koenig).
  Vec6 nu;
  nu << 1.0, -0.5, 0.2, 0.3, 0.7, -0.4;
  const Vec3 v_g = Vec3(nu.head<3>()) + Vec3(nu.tail<3>()).cross(mp.cg);
  const Vec3 w = nu.tail<3>();
  EXPECT_NEAR(mp.kinetic_energy(nu),
              0.5 * mp.mass * v_g.squaredNorm() + 0.5 * w.dot(mp.inertia_cg * w), 1e-13);
  MassProperties bad = mp;
  bad.mass = -1.0;
  EXPECT_THROW(bad.validate(), InputError);
  bad = mp;
  bad.inertia_cg = Vec3(1.0, 1.0, 3.0).asDiagonal(); // violates I1 + I2 >= I3
  EXPECT_THROW(bad.validate(), InputError);
  bad = mp;
  bad.added_mass(0, 1) = 5.0; // not symmetric
  EXPECT_THROW(bad.validate(), InputError);
  bad = mp;
  bad.added_mass(1, 1) = -100.0; // M not positive definite
  EXPECT_THROW(bad.validate(), InputError);
  EXPECT_THROW(RigidBody{bad}, InputError);
}

TEST(MassProperties, KirchhoffTermsReduceToTheMmgEquations) {
  // Yasukawa & Yoshimura (2015) eq. 4 in MMG axes: X = -(m + m_y) v r - x_G m r^2,
  // Y = (m + m_x) u r, N = x_G m u r (the Munk moment is part of the hull model N_H).
  const double m = 100.0, mx = 8.0, my = 60.0, x_g = 0.2;
  MassProperties mp = MassProperties::box(m, 4.0, 0.7, 0.5, Vec3(x_g, 0.0, 0.0));
  mp.added_mass.diagonal() << mx, my, 0.0, 0.0, 0.0, 40.0;
  mp.munk_moment = false;
  const double u = 1.3, v = -0.2, r = 0.15; // MMG axes: v to starboard, r clockwise
  Vec6 nu_mmg;
  nu_mmg << u, v, 0.0, 0.0, 0.0, r;
  const MassProperties internal = mp; // x_G on the x axis and diagonal A: same in both frames
  const Vec6 n = mmg::convert(internal.coriolis(mmg::convert(nu_mmg)));
  EXPECT_NEAR(n(0), -(m + my) * v * r - x_g * m * r * r, 1e-12);
  EXPECT_NEAR(n(1), (m + mx) * u * r, 1e-12);
  EXPECT_NEAR(n(5), x_g * m * u * r, 1e-12);
  mp.munk_moment = true;
  const Vec6 with_munk = mmg::convert(mp.coriolis(mmg::convert(nu_mmg)));
  EXPECT_NEAR(with_munk(5) - n(5), (my - mx) * u * v, 1e-12);
}

TEST(Load, WrenchTransferIsFrameIndependent) {
  Pose pose;
  pose.position = Vec3(10.0, -4.0, 1.0);
  pose.orientation = quaternion_from_euler({0.1, 0.2, -1.0});
  const Vec3 point_body(1.0, 0.5, -0.2), force_body(3.0, -2.0, 7.0), moment_body(0.5, 1.0, -2.0);
  const Wrench in_body{force_body, moment_body, point_body, Frame::body};
  const Wrench in_earth{pose.orientation * force_body, pose.orientation * moment_body,
                        pose.point_to_earth(point_body), Frame::earth};
  const Vec6 a = generalized_force(in_body, pose), b = generalized_force(in_earth, pose);
  EXPECT_LT((a - b).norm(), 1e-13);
  EXPECT_LT((Vec3(a.tail<3>()) - (moment_body + point_body.cross(force_body))).norm(), 1e-14);
}

TEST(Load, AnalyticJacobianMatchesNumerical) {
  Mat6 d = Mat6::Zero();
  d.diagonal() << 10.0, 20.0, 30.0, 1.0, 2.0, 3.0;
  d(1, 5) = d(5, 1) = 4.0;
  const LinearDamping damping(d);
  BodyState s;
  s.pose.orientation = quaternion_from_euler({0.1, 0.0, 0.5});
  s.velocity << 1.0, 0.2, -0.1, 0.05, 0.0, 0.3;
  const auto analytic = damping.jacobian(0.0, s);
  ASSERT_TRUE(analytic.has_value());
  EXPECT_LT((*analytic - numerical_jacobian(damping, 0.0, s)).norm(), 1e-6);
  // Gravity and buoyancy through offset points: the rotation derivatives.
  const Gravity gravity(5.0, Vec3(0.1, 0.0, -0.3));
  const Buoyancy buoyancy(0.004, Vec3(0.05, 0.02, 0.2));
  for (const Load *load :
       {static_cast<const Load *>(&gravity), static_cast<const Load *>(&buoyancy)}) {
    const auto j = load->jacobian(0.0, s);
    ASSERT_TRUE(j.has_value());
    const LoadJacobian numeric = numerical_jacobian(*load, 0.0, s);
    EXPECT_GT(numeric.block(3, 3, 3, 3).norm(), 1.0);
    EXPECT_LT((*j - numeric).norm(), 1e-6 * numeric.norm());
  }
  EXPECT_FALSE(HydrostaticRestoring(Mat3::Identity(), 0.0).jacobian(0.0, s).has_value());
}

TEST(Load, GravityAndBuoyancyGiveTheRightingMoment) {
  // Submerged body, B above G by BG: righting moment -W BG sin(phi) about x.
  const double w = 1000.0 * units::g0, bg = 0.1, phi = 0.3;
  RigidBody body(MassProperties::box(1000.0, 2.0, 1.0, 1.0));
  body.loads().add(std::make_unique<Gravity>(1000.0, Vec3::Zero()));
  body.loads().add(std::make_unique<Buoyancy>(1.0, Vec3(0.0, 0.0, bg)));
  BodyState s;
  s.pose.orientation = quaternion_from_euler({phi, 0.0, 0.0});
  const Vec6 tau = body.loads().total(0.0, s);
  EXPECT_NEAR(tau(3), -w * bg * std::sin(phi), 1e-9);
  EXPECT_NEAR(tau.head<3>().norm(), 0.0, 1e-9);
}

TEST(Load, SummedLoadsMatchTheirWrenches) {
  // LoadSet sums constant vertical forces and linear damping at add(); the total must equal
  // the sum of generalized_force(wrench()) of every load, with general loads mixed in.
  Mat6 d = Mat6::Zero();
  d.diagonal() << 100.0, 800.0, 800.0, 50.0, 900.0, 900.0;
  d(0, 4) = d(4, 0) = 30.0;
  std::vector<std::unique_ptr<Load>> loads;
  loads.push_back(std::make_unique<Gravity>(1000.0, Vec3(0.1, 0.0, -0.05)));
  loads.push_back(std::make_unique<FunctionLoad>("push", [](double t, const BodyState &) {
    return Wrench{Vec3(10.0 * t, 2.0, -3.0), Vec3(0.5, 0.0, 1.0), Vec3(1.0, 2.0, 0.5),
                  Frame::earth};
  }));
  loads.push_back(std::make_unique<Buoyancy>(1.0, Vec3(0.1, 0.02, 0.1)));
  loads.push_back(std::make_unique<LinearDamping>(d));
  loads.push_back(std::make_unique<LinearDamping>(0.5 * d));
  loads.push_back(std::make_unique<HydrostaticRestoring>(Mat3::Identity() * 1e4, -0.2));
  BodyState s;
  s.pose.position = Vec3(3.0, -1.0, 0.4);
  s.pose.orientation = quaternion_from_euler({0.3, -0.2, 1.1});
  s.velocity << 2.0, 0.1, -0.05, 0.02, 0.03, 0.1;
  Vec6 expected = Vec6::Zero();
  double scale = 0.0;
  for (const auto &load : loads) {
    const Vec6 tau = generalized_force(load->wrench(0.7, s), s.pose);
    expected += tau;
    scale += tau.norm();
  }
  LoadSet set;
  for (auto &load : loads)
    set.add(std::move(load));
  ASSERT_EQ(set.size(), 6U);
  EXPECT_EQ(set[1].name(), "push");
  EXPECT_GT(scale, 1e4);
  EXPECT_LT((set.total(0.7, s) - expected).norm(), 1e-14 * scale);
  Vec6 accumulated = Vec6::Ones();
  set.accumulate(0.7, s, accumulated);
  EXPECT_LT((accumulated - Vec6::Ones() - expected).norm(), 1e-14 * scale);
}

TEST(Mmg, ConversionsAreInvolutionsAndConsistent) {
  BodyState s;
  s.pose.position = Vec3(3.0, 4.0, -1.0);
  s.pose.orientation = quaternion_from_euler({0.1, 0.2, 0.6});
  s.velocity << 1.0, 0.2, 0.1, 0.01, 0.02, 0.03;
  const BodyState m = mmg::convert(s);
  EXPECT_EQ(m.pose.position, Vec3(3.0, -4.0, 1.0));
  EXPECT_EQ(mmg::convert(m).velocity, s.velocity);
  EXPECT_EQ(mmg::convert(m).pose.position, s.pose.position);
  const EulerAngles e = euler_from_quaternion(m.pose.orientation);
  EXPECT_NEAR(e.roll, 0.1, 1e-14);
  EXPECT_NEAR(e.pitch, -0.2, 1e-14);
  EXPECT_NEAR(e.yaw, -0.6, 1e-14); // internal yaw to port = negative MMG heading
  // The MMG rotation is P T P: earth components of the body x axis agree after conversion.
  EXPECT_LT((m.pose.rotation().col(0) - mmg::convert(Vec3(s.pose.rotation().col(0)))).norm(),
            1e-15);
  const mmg::PlanarState p{10.0, -5.0, 0.7, 2.0, -0.3, 0.05};
  const mmg::PlanarState back = mmg::to_planar(mmg::from_planar(p));
  EXPECT_NEAR(back.x, p.x, 1e-15);
  EXPECT_NEAR(back.y, p.y, 1e-15);
  EXPECT_NEAR(back.psi, p.psi, 1e-15);
  EXPECT_NEAR(back.u, p.u, 1e-15);
  EXPECT_NEAR(back.v, p.v, 1e-15);
  EXPECT_NEAR(back.r, p.r, 1e-15);
  // A starboard (MMG) turn at positive r moves the ship towards +y_mmg (east).
  BodyState turning = mmg::from_planar({0.0, 0.0, 0.0, 1.0, 0.0, 0.1});
  EXPECT_NEAR(turning.velocity(5), -0.1, 1e-15); // internal r: clockwise seen from z up
}

} // namespace
} // namespace vtank::rbd
