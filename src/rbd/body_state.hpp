#pragma once
/// Rigid-body state: pose (position + unit quaternion) and 6-vector velocity, with the one
/// function that applies an increment on the manifold R^3 x SO(3). Frames
/// (../shared/spec/rigid-body.md): earth GS z up; body x forward, y port, z up; the body
/// reference point O need not be the centre of gravity.
#include "vtank/core/rotation.hpp"
#include "vtank/core/types.hpp"

namespace vtank::rbd {

/// Position of the body reference point O in earth axes [m] and orientation q (body → earth).
struct Pose {
  Vec3 position = Vec3::Zero();
  Quat orientation = Quat::Identity();

  /// Pose after the increment (dr, theta): position + dr (earth axes [m]), orientation
  /// q Exp(theta) with theta a body-axes rotation vector [rad]. The only place in vtank where
  /// an orientation is renormalised, so integrators never do it by hand.
  [[nodiscard]] Pose plus(const Vec3 &dr_earth, const Vec3 &theta_body) const {
    Pose p;
    p.position = position + dr_earth;
    p.orientation = (orientation * exp_map(theta_body)).normalized();
    return p;
  }
  /// Same with the increment as one 6-vector (dr_earth, theta_body).
  [[nodiscard]] Pose plus(const Vec6 &increment) const {
    return plus(Vec3(increment.head<3>()), Vec3(increment.tail<3>()));
  }
  /// The increment d with base.plus(d) == *this (rotation angle in [0, pi]).
  [[nodiscard]] Vec6 minus(const Pose &base) const {
    Vec6 d;
    d.head<3>() = position - base.position;
    d.tail<3>() = log_map(base.orientation.conjugate() * orientation);
    return d;
  }
  /// T (body → earth).
  [[nodiscard]] Mat3 rotation() const { return orientation.toRotationMatrix(); }
  /// Yaw–pitch–roll (derived output; valid through +-90 deg pitch).
  [[nodiscard]] EulerAngles euler() const { return euler_from_quaternion(orientation); }
  /// Earth position of a point given in body axes relative to O.
  [[nodiscard]] Vec3 point_to_earth(const Vec3 &body_point) const {
    return position + orientation * body_point;
  }
};

/// Pose and velocity. velocity = (v, omega) of the reference point O in body axes
/// [m/s, rad/s], i.e. (u, v, w, p, q, r) in the body frame of the spec.
struct BodyState {
  Pose pose;
  Vec6 velocity = Vec6::Zero();

  /// (v, omega) in earth axes.
  [[nodiscard]] Vec6 velocity_earth() const {
    Vec6 e;
    e.head<3>() = pose.orientation * Vec3(velocity.head<3>());
    e.tail<3>() = pose.orientation * Vec3(velocity.tail<3>());
    return e;
  }
  /// Velocity of a body point (body axes relative to O), in earth axes: v + omega x r.
  [[nodiscard]] Vec3 point_velocity_earth(const Vec3 &body_point) const {
    const Vec3 v = velocity.head<3>(), w = velocity.tail<3>();
    return pose.orientation * Vec3(v + w.cross(body_point));
  }
};

} // namespace vtank::rbd
