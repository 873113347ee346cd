/// Rotations: logarithm, Jacobian and Euler-angle conversions (see rotation.hpp).
#include "vtank/core/rotation.hpp"

namespace vtank {

Vec3 log_map(const Quat &q_in) {
  Quat q = q_in.normalized();
  if (q.w() < 0.0) // same rotation, angle in [0, pi]
    q.coeffs() = -q.coeffs();
  const Vec3 v = q.vec();
  const double s = v.norm();
  const double angle = 2.0 * std::atan2(s, q.w());
  if (s < 1e-12)
    return (2.0 / q.w()) * v; // angle ~ 2 s / w
  return (angle / s) * v;
}

Mat3 right_jacobian(const Vec3 &theta) {
  const double a2 = theta.squaredNorm();
  const Mat3 s = skew(theta);
  double b, c; // (1 - cos a)/a^2, (a - sin a)/a^3
  if (a2 < 1e-6) {
    b = 0.5 - a2 / 24.0 + a2 * a2 / 720.0;
    c = 1.0 / 6.0 - a2 / 120.0 + a2 * a2 / 5040.0;
  } else {
    const double a = std::sqrt(a2);
    b = (1.0 - std::cos(a)) / a2;
    c = (a - std::sin(a)) / (a2 * a);
  }
  return Mat3::Identity() - b * s + c * s * s;
}

EulerAngles euler_from_rotation(const Mat3 &t) {
  EulerAngles e;
  const double cos_pitch = std::hypot(t(2, 1), t(2, 2));
  e.pitch = std::atan2(-t(2, 0), cos_pitch);
  if (cos_pitch > 1e-12) {
    e.yaw = std::atan2(t(1, 0), t(0, 0));
    e.roll = std::atan2(t(2, 1), t(2, 2));
  } else { // gimbal lock: only psi -+ phi is defined; put it all into yaw
    e.roll = 0.0;
    e.yaw = std::atan2(-t(0, 1), t(1, 1));
  }
  return e;
}

EulerAngles euler_from_quaternion(const Quat &q) {
  return euler_from_rotation(q.normalized().toRotationMatrix());
}

Quat quaternion_from_euler(const EulerAngles &a) {
  const Quat qz(Eigen::AngleAxisd(a.yaw, Vec3::UnitZ()));
  const Quat qy(Eigen::AngleAxisd(a.pitch, Vec3::UnitY()));
  const Quat qx(Eigen::AngleAxisd(a.roll, Vec3::UnitX()));
  return (qz * qy * qx).normalized();
}

Mat3 euler_rate_matrix(const EulerAngles &a) {
  const double cp = std::cos(a.pitch), sp = std::sin(a.pitch);
  const double cy = std::cos(a.yaw), sy = std::sin(a.yaw);
  Mat3 e;
  e << cy * cp, -sy, 0.0, sy * cp, cy, 0.0, -sp, 0.0, 1.0;
  return e;
}

} // namespace vtank
