#pragma once
/// Constraints by independent coordinates (../shared/spec/rigid-body.md, "Constraints"): the
/// body velocity nu (body axes at O) is written through six quasi-velocities w,
///   nu = G(pose) w,   w = S qdot + w'(t),
/// where S selects the f free components (qdot) and w'(t) are the prescribed ones. Translation
/// components of w are the velocity of O in body, earth or horizontal-body axes (x, y rotated by
/// the yaw angle, z = earth Z); rotation components are the body angular velocity (all three
/// free) or the Euler rates (dphi, dtheta, dpsi; needed when any rotation is restrained, singular
/// at +-90 deg pitch). Projecting Newton–Euler with J = G S eliminates the reactions:
///   (J^T M J) qddot = J^T (tau - N(nu) - M (G dw'/dt + dG/dt w)),
/// and the reaction wrench on the body is M dnu/dt + N - tau (see RigidBody).
#include "vtank/rbd/body_state.hpp"
#include "vtank/rbd/prescribed_motion.hpp"

#include <array>
#include <memory>

namespace vtank::rbd {

enum class TranslationAxes { body, earth, horizontal };
enum class RotationAxes { body, euler };

/// Which of the six quasi-velocity components are free (true) and how the others move.
class Constraint {
public:
  /// Free 6-DOF body: w = nu, nothing prescribed.
  Constraint() = default;
  /// `free[k]` for k = 0..5 (translations x, y, z, then rotations). Restrained components
  /// follow `motion` (null = held at zero rate). InputError for Euler-free-body mismatches.
  Constraint(TranslationAxes translation, RotationAxes rotation, std::array<bool, 6> free,
             std::shared_ptr<const PrescribedMotion> motion = nullptr);

  /// Fully restrained in earth axes at a fixed pose (captive test, no motion).
  static Constraint fixed();
  /// Everything prescribed by `motion` (captive / PMM test).
  static Constraint prescribed(TranslationAxes translation,
                               std::shared_ptr<const PrescribedMotion> motion);

  [[nodiscard]] bool is_free_body() const { return free_body_; }
  [[nodiscard]] int n_free() const { return n_free_; }
  [[nodiscard]] bool is_free(int k) const { return free_[static_cast<std::size_t>(k)]; }
  [[nodiscard]] TranslationAxes translation_axes() const { return translation_; }
  [[nodiscard]] RotationAxes rotation_axes() const { return rotation_; }

  /// G(pose) with nu = G w.
  [[nodiscard]] Mat6 quasi_to_body(const Pose &pose) const;
  /// dG/dt w along the motion with quasi-velocity w.
  [[nodiscard]] Vec6 quasi_to_body_rate(const Pose &pose, const Vec6 &w) const;
  /// w = G^-1 nu.
  [[nodiscard]] Vec6 quasi_velocity(const Pose &pose, const Vec6 &nu) const;
  /// Replaces the prescribed components of w by w'(t); `acceleration` gets dw'/dt in the
  /// prescribed slots and zero in the free ones.
  void enforce(double t, Vec6 &w, Vec6 &acceleration) const;

private:
  TranslationAxes translation_ = TranslationAxes::body;
  RotationAxes rotation_ = RotationAxes::body;
  std::array<bool, 6> free_{true, true, true, true, true, true};
  std::shared_ptr<const PrescribedMotion> motion_;
  int n_free_ = 6;
  bool free_body_ = true;
};

} // namespace vtank::rbd
