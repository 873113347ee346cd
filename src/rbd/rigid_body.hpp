#pragma once
/// A rigid body: mass properties, loads and a constraint; evaluates the equations of motion at
/// the reference point O in body axes (Kirchhoff form, M constant):
///   M dnu/dt + N(nu) = tau + tau_reaction,
/// with the reactions eliminated by the independent-coordinate projection of constraint.hpp.
#include "vtank/rbd/constraint.hpp"
#include "vtank/rbd/load.hpp"
#include "vtank/rbd/mass_properties.hpp"

namespace vtank::rbd {

/// Result of one evaluation of the equations of motion.
struct Dynamics {
  Vec6 velocity;           ///< nu = G w (prescribed parts enforced), body axes at O
  Vec6 quasi_acceleration; ///< dw/dt
  Vec6 acceleration;       ///< dnu/dt, body axes at O
  Vec6 applied;            ///< tau: loads + external generalized force, body axes at O
  Vec6 reaction;           ///< wrench of the constraint on the body, body axes at O
};

class RigidBody {
public:
  /// InputError when the mass properties are invalid.
  explicit RigidBody(MassProperties mass, Constraint constraint = Constraint());

  [[nodiscard]] const MassProperties &mass_properties() const { return mass_; }
  [[nodiscard]] const Constraint &constraint() const { return constraint_; }
  void set_constraint(Constraint constraint) { constraint_ = std::move(constraint); }
  [[nodiscard]] LoadSet &loads() { return loads_; }
  [[nodiscard]] const LoadSet &loads() const { return loads_; }
  /// M = M_RB + A and its inverse.
  [[nodiscard]] const Mat6 &mass_matrix() const { return m_; }

  /// Equations of motion at time t for the pose and quasi-velocity w (components of w that
  /// are prescribed are replaced by the motion's values). `external` is an additional
  /// generalized force (body axes at O), e.g. the CFD force integration.
  [[nodiscard]] Dynamics evaluate(double t, const Pose &pose, const Vec6 &w,
                                  const Vec6 &external = Vec6::Zero()) const;
  /// The part of evaluate() integrators need: nu and dw/dt (no reactions, no copies).
  void rates(double t, const Pose &pose, const Vec6 &w, const Vec6 &external, Vec6 &velocity,
             Vec6 &quasi_acceleration) const;
  /// Same at a body state (w from its velocity).
  [[nodiscard]] Dynamics evaluate(double t, const BodyState &state,
                                  const Vec6 &external = Vec6::Zero()) const {
    return evaluate(t, state.pose, constraint_.quasi_velocity(state.pose, state.velocity),
                    external);
  }
  /// State with nu = G enforce(t, w).
  [[nodiscard]] BodyState consistent_state(double t, const Pose &pose, const Vec6 &w) const;
  /// Kinetic energy [J] of a state (rigid body plus added mass).
  [[nodiscard]] double kinetic_energy(const BodyState &state) const {
    return 0.5 * state.velocity.dot(m_ * state.velocity);
  }
  /// Angular momentum about the CG in earth axes [kg m^2/s] (rigid body only; conserved for
  /// a torque-free body without added mass).
  [[nodiscard]] Vec3 angular_momentum_earth(const BodyState &state) const;

private:
  MassProperties mass_;
  Constraint constraint_;
  LoadSet loads_;
  Mat6 m_, m_inverse_, m_rb_;
};

} // namespace vtank::rbd
