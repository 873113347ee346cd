/// Mass properties at the reference point (see mass_properties.hpp).
#include "vtank/rbd/mass_properties.hpp"

#include "vtank/core/error.hpp"
#include "vtank/core/rotation.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include <cmath>
#include <string>

namespace vtank::rbd {

Mat3 MassProperties::inertia_origin() const {
  const Mat3 s = skew(cg);
  return inertia_cg - mass * s * s;
}

Mat6 MassProperties::rigid_body_matrix() const {
  const Mat3 s = skew(cg);
  Mat6 m = Mat6::Zero();
  m.topLeftCorner<3, 3>() = mass * Mat3::Identity();
  m.topRightCorner<3, 3>() = -mass * s;
  m.bottomLeftCorner<3, 3>() = mass * s;
  m.bottomRightCorner<3, 3>() = inertia_origin();
  return m;
}

Mat6 MassProperties::matrix() const { return rigid_body_matrix() + added_mass; }

Vec6 MassProperties::coriolis(const Vec6 &nu) const {
  return kirchhoff_coriolis(nu, matrix() * nu, rigid_body_matrix() * nu, munk_moment);
}

double MassProperties::kinetic_energy(const Vec6 &nu) const { return 0.5 * nu.dot(matrix() * nu); }

void MassProperties::validate() const {
  if (!(mass > 0.0) || !std::isfinite(mass))
    throw InputError("mass properties: mass must be positive, got " + std::to_string(mass));
  if (!cg.allFinite() || !inertia_cg.allFinite() || !added_mass.allFinite())
    throw InputError("mass properties: non-finite centre of gravity, inertia or added mass");
  if ((inertia_cg - inertia_cg.transpose()).norm() > 1e-12 * inertia_cg.norm())
    throw InputError("mass properties: inertia tensor is not symmetric");
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(inertia_cg);
  const Vec3 j = eig.eigenvalues();
  const double tol = 1e-12 * j.cwiseAbs().maxCoeff();
  if (!(j.minCoeff() > 0.0) || j(0) + j(1) < j(2) - tol)
    throw InputError("mass properties: inertia tensor about the CG is not positive definite "
                     "or violates the triangle inequality of principal moments");
  if ((added_mass - added_mass.transpose()).norm() > 1e-9 * std::max(1.0, added_mass.norm()))
    throw InputError("mass properties: added-mass matrix is not symmetric");
  const Eigen::LLT<Mat6> llt(matrix());
  if (llt.info() != Eigen::Success)
    throw InputError("mass properties: rigid-body plus added mass is not positive definite");
}

MassProperties MassProperties::box(double mass, double length, double breadth, double height,
                                   const Vec3 &cg) {
  MassProperties p;
  p.mass = mass;
  p.cg = cg;
  const double l2 = length * length, b2 = breadth * breadth, h2 = height * height;
  p.inertia_cg = (mass / 12.0 * Vec3(b2 + h2, l2 + h2, l2 + b2)).asDiagonal();
  return p;
}

} // namespace vtank::rbd
