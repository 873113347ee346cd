#pragma once
/// Conversions between the internal convention (earth z up; body x forward, y port, z up;
/// ../shared/spec/rigid-body.md) and the MMG/ITTC convention of the maneuvering literature
/// (earth x north, y east, z down; body x forward, y starboard, z down; heading psi clockwise
/// positive, Yasukawa & Yoshimura 2015, J. Mar. Sci. Technol. 20, fig. 1). The two frames differ
/// by a rotation P = diag(1, -1, -1) (half a turn about x), a proper rotation, so vectors and
/// pseudo-vectors (angular velocity, moments) transform alike: (a, b, c) -> (a, -b, -c). Euler
/// angles: (phi, theta, psi) -> (phi, -theta, -psi). Each conversion is its own inverse.
#include "vtank/rbd/body_state.hpp"

namespace vtank::rbd::mmg {

/// Position, velocity, force, angular velocity or moment: flips y and z.
inline Vec3 convert(const Vec3 &a) { return Vec3(a.x(), -a.y(), -a.z()); }
/// (linear, angular) 6-vector: (u, v, w, p, q, r) or (X, Y, Z, K, M, N).
inline Vec6 convert(const Vec6 &a) {
  Vec6 b;
  b << a(0), -a(1), -a(2), a(3), -a(4), -a(5);
  return b;
}
/// Orientation: q_mmg = P q P as a quaternion, (w, x, -y, -z).
inline Quat convert(const Quat &q) { return Quat(q.w(), q.x(), -q.y(), -q.z()); }
/// Ship Euler angles: roll unchanged, pitch and yaw change sign (psi_mmg clockwise from north).
inline EulerAngles convert(const EulerAngles &e) { return {e.roll, -e.pitch, -e.yaw}; }
/// A 6x6 matrix acting between 6-vectors (added mass, damping): P6 A P6.
inline Mat6 convert(const Mat6 &a) {
  Vec6 p;
  p << 1.0, -1.0, -1.0, 1.0, -1.0, -1.0;
  return p.asDiagonal() * a * p.asDiagonal();
}
/// Whole state: position, orientation and body velocities.
inline BodyState convert(const BodyState &s) {
  BodyState m;
  m.pose.position = convert(s.pose.position);
  m.pose.orientation = convert(s.pose.orientation);
  m.velocity = convert(s.velocity);
  return m;
}

/// Planar MMG state (x, y, psi, u, v_m, r) [m, m, rad, m/s, m/s, rad/s] of a state in the
/// internal convention (v_m to starboard, psi clockwise, r clockwise from above).
struct PlanarState {
  double x = 0.0, y = 0.0, psi = 0.0, u = 0.0, v = 0.0, r = 0.0;
};
inline PlanarState to_planar(const BodyState &s) {
  const BodyState m = convert(s);
  return {m.pose.position.x(), m.pose.position.y(), euler_from_quaternion(m.pose.orientation).yaw,
          m.velocity(0),       m.velocity(1),       m.velocity(5)};
}
/// Internal-convention state of an upright planar MMG state (z = 0, no heel or trim).
inline BodyState from_planar(const PlanarState &p) {
  BodyState m;
  m.pose.position = Vec3(p.x, p.y, 0.0);
  m.pose.orientation = quaternion_from_euler({0.0, 0.0, p.psi});
  m.velocity << p.u, p.v, 0.0, 0.0, 0.0, p.r;
  return convert(m);
}

} // namespace vtank::rbd::mmg
