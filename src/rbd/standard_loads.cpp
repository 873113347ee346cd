/// Analytic loads (see standard_loads.hpp).
#include "vtank/rbd/standard_loads.hpp"

#include "vtank/core/error.hpp"
#include "vtank/core/rotation.hpp"

#include <cmath>

namespace vtank::rbd {
namespace {

// Generalized force of a constant earth-vertical force f Z through a body point c: the force
// in body axes is f z_b with z_b = T^T Z; rotating the body by theta (body axes) changes it by
// f z_b x theta, so d(force)/d(theta) = f [z_b]x and d(moment)/d(theta) = [c]x f [z_b]x.
LoadJacobian vertical_force_jacobian(double f, const Vec3 &c, const Quat &q) {
  LoadJacobian j = LoadJacobian::Zero();
  const Mat3 d_force = f * skew(earth_z_in_body(q));
  j.block<3, 3>(0, 3) = d_force;
  j.block<3, 3>(3, 3) = skew(c) * d_force;
  return j;
}

} // namespace

Gravity::Gravity(double mass, const Vec3 &cg, double g) : weight_(mass * g), cg_(cg) {
  if (!(mass > 0.0) || !(g >= 0.0))
    throw InputError("gravity: mass must be positive and g non-negative");
}

Wrench Gravity::wrench(double, const BodyState &state) const {
  // Body components of -W e_Z: no rotation of the point needed.
  const Vec3 force = -weight_ * earth_z_in_body(state.pose.orientation);
  return Wrench::force_at(force, cg_, Frame::body);
}

void Gravity::accumulate(double, const BodyState &state, Vec6 &tau) const {
  const Vec3 force = -weight_ * earth_z_in_body(state.pose.orientation);
  tau.head<3>() += force;
  tau.tail<3>() += cg_.cross(force);
}

std::optional<LoadJacobian> Gravity::jacobian(double, const BodyState &state) const {
  return vertical_force_jacobian(-weight_, cg_, state.pose.orientation);
}

Buoyancy::Buoyancy(double volume, const Vec3 &centre, double density, double g)
    : force_(density * g * volume), centre_(centre) {
  if (!(volume >= 0.0) || !(density > 0.0) || !(g >= 0.0))
    throw InputError("buoyancy: volume, density and g must be non-negative");
}

Wrench Buoyancy::wrench(double, const BodyState &state) const {
  const Vec3 force = force_ * earth_z_in_body(state.pose.orientation);
  return Wrench::force_at(force, centre_, Frame::body);
}

void Buoyancy::accumulate(double, const BodyState &state, Vec6 &tau) const {
  const Vec3 force = force_ * earth_z_in_body(state.pose.orientation);
  tau.head<3>() += force;
  tau.tail<3>() += centre_.cross(force);
}

std::optional<LoadJacobian> Buoyancy::jacobian(double, const BodyState &state) const {
  return vertical_force_jacobian(force_, centre_, state.pose.orientation);
}

HydrostaticRestoring::HydrostaticRestoring(const Mat3 &stiffness, double z_equilibrium)
    : c_(stiffness), z_eq_(z_equilibrium) {
  if ((c_ - c_.transpose()).norm() > 1e-12 * c_.norm())
    throw InputError("hydrostatic restoring: stiffness matrix must be symmetric");
}

Wrench HydrostaticRestoring::wrench(double, const BodyState &state) const {
  const EulerAngles e = state.pose.euler();
  const Vec3 restoring = -c_ * Vec3(state.pose.position.z() - z_eq_, e.roll, e.pitch);
  Wrench w;
  w.frame = Frame::body;
  w.force = restoring(0) * earth_z_in_body(state.pose.orientation);
  w.moment = Vec3(restoring(1), restoring(2), 0.0);
  return w;
}

LinearDamping::LinearDamping(const Mat6 &damping) : d_(damping) {
  if (!d_.allFinite())
    throw InputError("linear damping: non-finite damping matrix");
}

Wrench LinearDamping::wrench(double, const BodyState &state) const {
  const Vec6 tau = -d_ * state.velocity;
  return {tau.head<3>(), tau.tail<3>(), Vec3::Zero(), Frame::body};
}

void LinearDamping::accumulate(double, const BodyState &state, Vec6 &tau) const {
  tau.noalias() -= d_ * state.velocity;
}

std::optional<LoadJacobian> LinearDamping::jacobian(double, const BodyState &) const {
  LoadJacobian j = LoadJacobian::Zero();
  j.rightCols<6>() = -d_;
  return j;
}

FunctionLoad::FunctionLoad(std::string name, Function function)
    : name_(std::move(name)), function_(std::move(function)) {
  if (!function_)
    throw InputError("function load '" + name_ + "': empty function");
}

} // namespace vtank::rbd
