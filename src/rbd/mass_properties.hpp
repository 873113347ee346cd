#pragma once
/// Mass properties at the body reference point O (body axes): mass, centre of gravity away
/// from O, full inertia tensor, and a constant 6x6 added-mass matrix. The generalized mass
/// M = M_RB + A and the velocity-dependent (Coriolis–centripetal) terms follow Kirchhoff's
/// equations for a body in an ideal fluid (Lamb 1932, art. 124; Fossen 2011, "Handbook of
/// marine craft hydrodynamics", eqs. 3.44 and 6.43).
#include "vtank/core/types.hpp"

namespace vtank::rbd {

struct MassProperties {
  double mass = 0.0;              ///< m [kg]
  Vec3 cg = Vec3::Zero();         ///< centre of gravity relative to O, body axes [m]
  Mat3 inertia_cg = Mat3::Zero(); ///< inertia tensor about the CG, body axes [kg m^2]
  Mat6 added_mass = Mat6::Zero(); ///< constant added mass A at O, body axes [kg, kg m, kg m^2]
                                  ///< (A = -[X_udot ...], e.g. diag(m_x, m_y, m_z, .., J_z))
  bool munk_moment = true;        ///< include the added-mass moment v x (A v)_lin (Munk
                                  ///< moment); MMG hull models set false (in their N_H)

  /// Rigid-body mass at O: [[m I, -m [r_g]x], [m [r_g]x, I_O]], I_O = I_G - m [r_g]x^2.
  [[nodiscard]] Mat6 rigid_body_matrix() const;
  /// M = M_RB + A (constant in body axes).
  [[nodiscard]] Mat6 matrix() const;
  /// Inertia tensor about O (parallel-axis theorem).
  [[nodiscard]] Mat3 inertia_origin() const;
  /// Velocity-dependent generalized force N(nu) with M dnu/dt + N(nu) = tau (body axes at O):
  /// N = [omega x P; omega x H + v x P], (P, H) = M nu (without the A part of P in v x P when
  /// munk_moment is false).
  [[nodiscard]] Vec6 coriolis(const Vec6 &velocity) const;
  /// Kinetic energy 1/2 nu^T M nu [J] (rigid body plus added mass).
  [[nodiscard]] double kinetic_energy(const Vec6 &velocity) const;
  /// InputError unless m > 0, I_G symmetric positive definite with the triangle inequalities,
  /// A symmetric with M positive definite.
  void validate() const;

  /// Uniform-density box-shaped body [kg, m]: a convenient test and example body.
  static MassProperties box(double mass, double length, double breadth, double height,
                            const Vec3 &cg = Vec3::Zero());
};

/// N(nu) from the momenta (P, H) = M nu and the rigid-body momenta M_RB nu (see coriolis()).
/// Inline: it sits on the per-stage path of the body integrators.
inline Vec6 kirchhoff_coriolis(const Vec6 &nu, const Vec6 &momentum, const Vec6 &rigid_momentum,
                               bool munk_moment) {
  const Vec3 v = nu.head<3>(), w = nu.tail<3>();
  const Vec3 p = momentum.head<3>(), h = momentum.tail<3>();
  Vec6 n;
  n.head<3>() = w.cross(p);
  n.tail<3>() = w.cross(h) + v.cross(munk_moment ? p : Vec3(rigid_momentum.head<3>()));
  return n;
}

} // namespace vtank::rbd
