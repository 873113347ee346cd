/// Independent-coordinate constraints (see constraint.hpp).
#include "vtank/rbd/constraint.hpp"

#include "vtank/core/error.hpp"

#include <cmath>

namespace vtank::rbd {
namespace {

Mat3 rotation_z(double yaw) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  Mat3 r;
  r << c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0;
  return r;
}

// Earth-frame translation axes A (columns) for the chosen translation axes.
Mat3 translation_frame(TranslationAxes axes, const Pose &pose, const Mat3 &r) {
  switch (axes) {
  case TranslationAxes::body:
    return r;
  case TranslationAxes::earth:
    return Mat3::Identity();
  case TranslationAxes::horizontal:
    return rotation_z(pose.euler().yaw);
  }
  return r;
}

} // namespace

Constraint::Constraint(TranslationAxes translation, RotationAxes rotation, std::array<bool, 6> free,
                       std::shared_ptr<const PrescribedMotion> motion)
    : translation_(translation), rotation_(rotation), free_(free), motion_(std::move(motion)) {
  n_free_ = 0;
  for (bool f : free_)
    n_free_ += f ? 1 : 0;
  const bool rotations_free = free_[3] && free_[4] && free_[5];
  if (rotation_ == RotationAxes::body && !rotations_free)
    throw InputError("constraint: restraining a rotation needs RotationAxes::euler "
                     "(body angular velocity is used only when all rotations are free)");
  free_body_ =
      n_free_ == 6 && translation_ == TranslationAxes::body && rotation_ == RotationAxes::body;
}

Constraint Constraint::fixed() {
  return Constraint(TranslationAxes::earth, RotationAxes::euler,
                    {false, false, false, false, false, false});
}

Constraint Constraint::prescribed(TranslationAxes translation,
                                  std::shared_ptr<const PrescribedMotion> motion) {
  if (!motion)
    throw InputError("constraint: prescribed motion is null");
  return Constraint(translation, RotationAxes::euler, {false, false, false, false, false, false},
                    std::move(motion));
}

Mat6 Constraint::quasi_to_body(const Pose &pose) const {
  Mat6 g = Mat6::Identity();
  if (free_body_)
    return g;
  const Mat3 r = pose.rotation();
  g.topLeftCorner<3, 3>() = r.transpose() * translation_frame(translation_, pose, r);
  if (rotation_ == RotationAxes::euler)
    g.bottomRightCorner<3, 3>() = r.transpose() * euler_rate_matrix(pose.euler());
  return g;
}

Vec6 Constraint::quasi_to_body_rate(const Pose &pose, const Vec6 &w) const {
  Vec6 c = Vec6::Zero();
  if (free_body_)
    return c;
  const Mat3 r = pose.rotation();
  const EulerAngles e = pose.euler();
  const Mat3 rt = r.transpose();
  // Body angular velocity and Euler rates of the motion.
  Vec3 omega_body, euler_rates;
  if (rotation_ == RotationAxes::euler) {
    euler_rates = w.tail<3>();
    omega_body = rt * euler_rate_matrix(e) * euler_rates;
  } else {
    omega_body = w.tail<3>();
    euler_rates = euler_rate_matrix(e).lu().solve(r * omega_body);
  }
  const double cp = std::cos(e.pitch), sp = std::sin(e.pitch);
  const double cy = std::cos(e.yaw), sy = std::sin(e.yaw);
  const double dphi = euler_rates(0), dtheta = euler_rates(1), dpsi = euler_rates(2);
  // Translation block: d/dt (R^T A) = -[omega]x R^T A + R^T dA/dt.
  const Vec3 wt = w.head<3>();
  switch (translation_) {
  case TranslationAxes::body:
    break;
  case TranslationAxes::earth:
    c.head<3>() = -omega_body.cross(rt * wt);
    break;
  case TranslationAxes::horizontal: {
    const Vec3 a_wt = rotation_z(e.yaw) * wt;
    c.head<3>() = -omega_body.cross(rt * a_wt) + rt * Vec3(0.0, 0.0, dpsi).cross(a_wt);
    break;
  }
  }
  // Rotation block: d/dt (R^T E) w_R = -omega x omega + R^T dE/dt w_R = R^T dE/dt w_R.
  if (rotation_ == RotationAxes::euler) {
    const Vec3 de1(-sy * cp * dpsi - cy * sp * dtheta, cy * cp * dpsi - sy * sp * dtheta,
                   -cp * dtheta);
    const Vec3 de2(-cy * dpsi, -sy * dpsi, 0.0);
    c.tail<3>() = rt * (dphi * de1 + dtheta * de2);
  }
  return c;
}

Vec6 Constraint::quasi_velocity(const Pose &pose, const Vec6 &nu) const {
  if (free_body_)
    return nu;
  const Mat6 g = quasi_to_body(pose);
  Vec6 w;
  w.head<3>() = g.topLeftCorner<3, 3>().transpose() * nu.head<3>(); // orthogonal block
  if (rotation_ == RotationAxes::euler)
    w.tail<3>() = g.bottomRightCorner<3, 3>().lu().solve(nu.tail<3>());
  else
    w.tail<3>() = nu.tail<3>();
  return w;
}

void Constraint::enforce(double t, Vec6 &w, Vec6 &acceleration) const {
  acceleration.setZero();
  if (n_free_ == 6)
    return;
  Vec6 rate = Vec6::Zero(), accel = Vec6::Zero();
  if (motion_)
    motion_->evaluate(t, rate, accel);
  for (int k = 0; k < 6; ++k) {
    if (!free_[static_cast<std::size_t>(k)]) {
      w(k) = rate(k);
      acceleration(k) = accel(k);
    }
  }
}

} // namespace vtank::rbd
