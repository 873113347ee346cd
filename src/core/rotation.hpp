#pragma once
/// Rotations: skew matrices, the Rodrigues rotation operator, the SO(3)/unit-quaternion
/// exponential map with its right Jacobian, and ship-convention Euler angles (yaw–pitch–roll).
/// Frames as in ../shared/spec/rigid-body.md: T (body → earth) = Rz(psi) Ry(theta) Rx(phi);
/// the earth frame is z up internally. Murray, Li & Sastry (1994), "A mathematical introduction
/// to robotic manipulation", ch. 2; Chirikjian (2012), "Stochastic models, information theory
/// and Lie groups", vol. 2, sec. 10.2 (Jacobians of SO(3)).
#include "vtank/core/types.hpp"

#include <cmath>

namespace vtank {

/// [a]x, the matrix with [a]x b = a x b.
inline Mat3 skew(const Vec3 &a) {
  Mat3 s;
  s << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
  return s;
}

/// Rodrigues rotation operator R(u, phi) = cos(phi) I + (1 - cos(phi)) u u^T + sin(phi) [u]x
/// (rotation by phi [rad] about the unit axis u; spec "rotation operator").
inline Mat3 rodrigues(const Vec3 &unit_axis, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return c * Mat3::Identity() + (1.0 - c) * unit_axis * unit_axis.transpose() + s * skew(unit_axis);
}

/// Unit quaternion of the rotation vector theta (angle |theta| [rad] about theta/|theta|):
/// Exp(theta) = (cos(|theta|/2), sin(|theta|/2) theta/|theta|). Exact; series near zero.
inline Quat exp_map(const Vec3 &theta) {
  const double angle2 = theta.squaredNorm();
  double w, k;         // k = sin(angle/2) / angle
  if (angle2 < 1e-4) { // |theta| < 0.01: series to a^6, truncation < 1e-22
    w = 1.0 - angle2 * (1.0 / 8.0 - angle2 * (1.0 / 384.0 - angle2 / 46080.0));
    k = 0.5 - angle2 * (1.0 / 48.0 - angle2 * (1.0 / 3840.0 - angle2 / 645120.0));
  } else {
    const double angle = std::sqrt(angle2);
    w = std::cos(0.5 * angle);
    k = std::sin(0.5 * angle) / angle;
  }
  return Quat(w, k * theta.x(), k * theta.y(), k * theta.z());
}

/// Rotation vector of a unit quaternion, angle in [0, pi] (the inverse of exp_map).
Vec3 log_map(const Quat &q);

/// Right Jacobian of SO(3): body angular velocity omega = J_r(theta) dtheta/dt for
/// R = R0 Exp(theta). J_r = I - (1 - cos a)/a^2 [theta]x + (a - sin a)/a^3 [theta]x^2, a = |theta|.
Mat3 right_jacobian(const Vec3 &theta);

/// Inverse right Jacobian: dtheta/dt = J_r^-1(theta) omega (the "dexp^-1" of Munthe-Kaas
/// methods), J_r^-1 = I + 1/2 [theta]x + (1/a^2 - (1 + cos a)/(2 a sin a)) [theta]x^2;
/// valid for |theta| < 2 pi, series near zero. Applied to a vector without forming the matrix.
inline Vec3 right_jacobian_inverse_times(const Vec3 &theta, const Vec3 &omega) {
  const double a2 = theta.squaredNorm();
  double c; // (1/a^2 - (1 + cos a)/(2 a sin a)) = 1/12 + a^2/720 + a^4/30240 + ...
  if (a2 < 1e-4) {
    c = 1.0 / 12.0 + a2 / 720.0 + a2 * a2 / 30240.0;
  } else {
    const double a = std::sqrt(a2);
    c = 1.0 / a2 - (1.0 + std::cos(a)) / (2.0 * a * std::sin(a));
  }
  const Vec3 t_cross_w = theta.cross(omega);
  return omega + 0.5 * t_cross_w + c * theta.cross(t_cross_w);
}

/// Ship-convention Euler angles [rad]: yaw psi about earth Z, then pitch theta about the new
/// y, then roll phi about the new x (T = Rz(psi) Ry(theta) Rx(phi)). Derived output only.
struct EulerAngles {
  double roll = 0.0;  ///< phi [rad]
  double pitch = 0.0; ///< theta [rad], in [-pi/2, pi/2]
  double yaw = 0.0;   ///< psi [rad], in (-pi, pi]
};

/// Euler angles from the rotation body → earth: psi = atan2(T21, T11),
/// theta = atan2(-T31, sqrt(T32^2 + T33^2)), phi = atan2(T32, T33) (atan2 forms, robust at
/// +-90 deg pitch; at exactly +-90 deg roll is set to 0 and the rotation goes into yaw).
EulerAngles euler_from_rotation(const Mat3 &t_body_to_earth);
EulerAngles euler_from_quaternion(const Quat &q);
/// Unit quaternion of Rz(psi) Ry(theta) Rx(phi).
Quat quaternion_from_euler(const EulerAngles &angles);
/// E(phi, theta, psi) with omega_earth = E (dphi/dt, dtheta/dt, dpsi/dt); its columns are the
/// earth components of the body x axis, the intermediate y axis and earth Z (spec).
Mat3 euler_rate_matrix(const EulerAngles &angles);

} // namespace vtank
