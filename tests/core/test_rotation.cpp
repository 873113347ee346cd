// Rotation utilities: Rodrigues operator, exponential map, SO(3) Jacobians, Euler angles.
#include "vtank/core/rotation.hpp"

#include <gtest/gtest.h>

#include <numbers>

namespace vtank {
namespace {

constexpr double pi = std::numbers::pi;

Vec3 vee(const Mat3 &s) { return Vec3(s(2, 1), s(0, 2), s(1, 0)); }

TEST(Rotation, SkewIsCrossProduct) {
  const Vec3 a(0.3, -1.2, 2.0), b(-0.7, 0.4, 1.1);
  EXPECT_LT((skew(a) * b - a.cross(b)).norm(), 1e-15);
}

TEST(Rotation, RodriguesIsOrthonormalAndMatchesAngleAxis) {
  const Vec3 u = Vec3(1.0, -2.0, 0.5).normalized();
  for (double angle : {0.0, 1e-9, 0.3, 2.0, pi, 5.0}) {
    const Mat3 r = rodrigues(u, angle);
    EXPECT_LT((r.transpose() * r - Mat3::Identity()).norm(), 1e-15);
    EXPECT_NEAR(r.determinant(), 1.0, 1e-15);
    EXPECT_LT((r - Eigen::AngleAxisd(angle, u).toRotationMatrix()).norm(), 1e-15);
  }
}

TEST(Rotation, ExpAndLogAreInverseIncludingTinyAngles) {
  for (double scale : {0.0, 1e-12, 1e-5, 1e-3, 0.009, 0.011, 0.5, 2.0, 3.1}) {
    const Vec3 theta = scale * Vec3(0.2, -0.9, 0.4).normalized();
    const Quat q = exp_map(theta);
    EXPECT_NEAR(q.norm(), 1.0, 1e-15);
    const Mat3 expected = scale == 0.0 ? Mat3::Identity()
                                       : Eigen::AngleAxisd(scale, theta / scale).toRotationMatrix();
    EXPECT_LT((q.toRotationMatrix() - expected).norm(), 1e-15);
    EXPECT_LT((log_map(q) - theta).norm(), 1e-14 * std::max(1.0, scale));
  }
  // Both sides of the series branch of exp_map (|theta| < 0.01) agree with the exact rotation.
  const Vec3 axis = Vec3(1.0, 1.0, 1.0).normalized();
  for (double angle : {1e-2 * (1.0 - 1e-9), 1e-2 * (1.0 + 1e-9), 5e-3}) {
    const Quat exact(Eigen::AngleAxisd(angle, axis));
    EXPECT_LT((exp_map(angle * axis).coeffs() - exact.coeffs()).norm(), 3e-16);
  }
}

TEST(Rotation, RightJacobianMapsRotationVectorRatesToBodyAngularVelocity) {
  // R(t) = Exp(theta + t w): body angular velocity at t = 0 by central differences.
  const double eps = 1e-6;
  for (double scale : {1e-7, 0.4, 2.5}) {
    const Vec3 theta = scale * Vec3(0.3, 0.5, -0.8).normalized();
    const Vec3 rate(0.7, -0.2, 0.9);
    const Mat3 r0 = exp_map(theta).toRotationMatrix();
    const Mat3 rp = exp_map(theta + eps * rate).toRotationMatrix();
    const Mat3 rm = exp_map(theta - eps * rate).toRotationMatrix();
    const Vec3 omega_body = vee(r0.transpose() * (rp - rm) / (2.0 * eps));
    EXPECT_LT((right_jacobian(theta) * rate - omega_body).norm(), 1e-8);
    EXPECT_LT((right_jacobian_inverse_times(theta, omega_body) - rate).norm(), 1e-8);
    const Vec3 w(0.1, 0.2, 0.3);
    EXPECT_LT((right_jacobian_inverse_times(theta, right_jacobian(theta) * w) - w).norm(), 1e-14);
  }
}

TEST(Rotation, EulerAnglesRoundTripThroughNinetyDegreesPitch) {
  for (double pitch_deg : {-89.999, -45.0, 0.0, 30.0, 89.0, 89.9999}) {
    const EulerAngles in{0.4, pitch_deg * pi / 180.0, -2.5};
    const EulerAngles out = euler_from_quaternion(quaternion_from_euler(in));
    EXPECT_NEAR(out.roll, in.roll, 1e-9);
    EXPECT_NEAR(out.pitch, in.pitch, 1e-12);
    EXPECT_NEAR(out.yaw, in.yaw, 1e-9);
  }
  // Exactly +-90 deg and beyond: the rotation is reproduced (angles are not unique there).
  for (double pitch : {pi / 2, -pi / 2, 2.0, -2.5}) {
    const Quat q = quaternion_from_euler({0.3, pitch, 1.0});
    const Mat3 back = quaternion_from_euler(euler_from_quaternion(q)).toRotationMatrix();
    EXPECT_LT((back - q.toRotationMatrix()).norm(), 1e-12);
  }
}

TEST(Rotation, EulerMatrixMatchesSpecFormula) {
  const EulerAngles e{0.2, -0.4, 1.3};
  const double cf = std::cos(e.roll), sf = std::sin(e.roll), ct = std::cos(e.pitch),
               st = std::sin(e.pitch), cp = std::cos(e.yaw), sp = std::sin(e.yaw);
  Mat3 t;
  t << ct * cp, sf * st * cp - cf * sp, cf * st * cp + sf * sp, ct * sp, sf * st * sp + cf * cp,
      cf * st * sp - sf * cp, -st, sf * ct, cf * ct;
  EXPECT_LT((quaternion_from_euler(e).toRotationMatrix() - t).norm(), 1e-15);
}

TEST(Rotation, EulerRateMatrixGivesEarthAngularVelocity) {
  const EulerAngles e{0.3, 0.5, -1.0};
  const Vec3 rates(0.4, -0.7, 1.1); // dphi, dtheta, dpsi [rad/s]
  const double eps = 1e-6;
  auto at = [&](double s) {
    return quaternion_from_euler(
               {e.roll + s * rates.x(), e.pitch + s * rates.y(), e.yaw + s * rates.z()})
        .toRotationMatrix();
  };
  const Mat3 t_dot = (at(eps) - at(-eps)) / (2.0 * eps);
  const Vec3 omega_earth = vee(t_dot * at(0.0).transpose());
  EXPECT_LT((euler_rate_matrix(e) * rates - omega_earth).norm(), 1e-8);
}

} // namespace
} // namespace vtank
