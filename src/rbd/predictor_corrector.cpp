/// Thesis predictor–corrector for fluid–body coupling (see predictor_corrector.hpp).
#include "vtank/rbd/predictor_corrector.hpp"

#include "vtank/core/error.hpp"

#include <Eigen/LU>

#include <stdexcept>
#include <string>

namespace vtank::rbd {

double relaxation_from_added_mass(double mass, double added_mass) {
  if (!(mass > 0.0) || !(mass + added_mass > 0.0))
    throw InputError("relaxation_from_added_mass: mass and mass + added mass must be positive");
  return mass / (mass + added_mass);
}

double added_mass_from_relaxation(double mass, double beta) {
  if (!(beta > 0.0 && beta <= 1.0))
    throw InputError("added_mass_from_relaxation: beta must be in (0, 1], got " +
                     std::to_string(beta));
  return mass * (1.0 - beta) / beta;
}

PredictorCorrector::PredictorCorrector(const RigidBody &body, CouplingOptions options)
    : body_(&body), options_(options) {
  for (int k = 0; k < 6; ++k)
    if (!(options_.relaxation(k) > 0.0 && options_.relaxation(k) <= 1.0))
      throw InputError("predictor-corrector: relaxation factors must be in (0, 1]");
  if (!(options_.velocity_tolerance > 0.0) || !(options_.angular_tolerance > 0.0))
    throw InputError("predictor-corrector: convergence tolerances must be positive");
  if (options_.kinematic_iterations < 1)
    throw InputError("predictor-corrector: kinematic_iterations must be >= 1");
}

void PredictorCorrector::reset(double t, const BodyState &state, const Vec6 &external) {
  const Constraint &constraint = body_->constraint();
  t_n_ = t_ = t;
  external_n_ = external_ = external;
  Vec6 unused;
  w_n_ = constraint.quasi_velocity(state.pose, state.velocity);
  constraint.enforce(t, w_n_, unused);
  state_n_ = state_ = body_->consistent_state(t, state.pose, w_n_);
  last_ = body_->evaluate(t, state_n_.pose, w_n_, external);
  wdot_n_ = last_.quasi_acceleration;
  w_ = w_before_ = w_star_ = w_n_;
  in_step_ = false;
  iterations_ = 0;
}

const BodyState &PredictorCorrector::predict(double dt) {
  if (!(dt > 0.0))
    throw std::invalid_argument("PredictorCorrector::predict: dt must be positive");
  dt_ = dt;
  t_ = t_n_ + dt;
  in_step_ = true;
  iterations_ = 0;
  // Explicit Euler on the velocities: the end-of-step acceleration taken equal to the start's.
  w_before_ = w_n_;
  nu_before_ = state_n_.velocity;
  w_star_ = w_n_ + dt * wdot_n_;
  w_ = w_star_;
  state_ = state_n_;
  update_pose();
  return state_;
}

const BodyState &PredictorCorrector::correct(const Vec6 &external) {
  if (!in_step_)
    throw std::logic_error("PredictorCorrector::correct before predict");
  external_ = external;
  last_ = body_->evaluate(t_, state_.pose, w_, external);
  w_before_ = w_;
  nu_before_ = state_.velocity;
  w_star_ = w_n_ + 0.5 * dt_ * (wdot_n_ + last_.quasi_acceleration);
  ++iterations_;
  w_ = relaxed(w_star_, w_before_, options_.relaxation);
  if (!options_.stabilising_added_mass.isZero(0.0)) {
    // (M_w + A_s) w^{i+1} = M_w w~ + A_s w^i with M_w = G^T M G at the iterate.
    const Mat6 g = body_->constraint().quasi_to_body(state_.pose);
    const Mat6 mw = g.transpose() * body_->mass_matrix() * g;
    w_ = w_before_ + (mw + options_.stabilising_added_mass).lu().solve(mw * (w_ - w_before_));
  }
  update_pose();
  return state_;
}

const BodyState &PredictorCorrector::relax(const Vec6 &beta) {
  if (!in_step_)
    throw std::logic_error("PredictorCorrector::relax before predict");
  for (int k = 0; k < 6; ++k)
    if (!(beta(k) > 0.0 && beta(k) <= 1.0))
      throw InputError("predictor-corrector: relaxation factors must be in (0, 1]");
  w_ = relaxed(w_star_, w_before_, beta);
  update_pose();
  return state_;
}

Vec6 PredictorCorrector::relaxed(const Vec6 &w_star, const Vec6 &w_iterate,
                                 const Vec6 &beta) const {
  return (beta.array() * w_star.array() + (1.0 - beta.array()) * w_iterate.array()).matrix();
}

void PredictorCorrector::update_pose() {
  const Constraint &constraint = body_->constraint();
  Vec6 w = w_, unused;
  constraint.enforce(t_, w, unused);
  const Pose &p0 = state_n_.pose;
  const Vec3 v0 = p0.orientation * Vec3(state_n_.velocity.head<3>());
  const Vec3 omega0 = p0.orientation * Vec3(state_n_.velocity.tail<3>());
  const int passes = constraint.is_free_body() ? 2 : options_.kinematic_iterations + 1;
  for (int pass = 0; pass < passes; ++pass) {
    const Vec6 nu = constraint.quasi_to_body(state_.pose) * w;
    const Vec3 v1 = state_.pose.orientation * Vec3(nu.head<3>());
    const Vec3 omega1 = state_.pose.orientation * Vec3(nu.tail<3>());
    // Rodrigues operator with the mid-step earth angular velocity: q1 = Exp(dt omega_mid) q0,
    // written as a body-axes increment of p0.
    const Vec3 rotation_earth = 0.5 * dt_ * (omega0 + omega1);
    const Vec3 dr = 0.5 * dt_ * (v0 + v1);
    state_.pose = p0.plus(dr, p0.orientation.conjugate() * rotation_earth);
    state_.velocity = nu;
  }
  state_.velocity = constraint.quasi_to_body(state_.pose) * w;
}

bool PredictorCorrector::converged() const {
  if (iterations_ == 0)
    return false;
  auto small = [&](const Vec3 &now, const Vec3 &before, double tol) {
    const double change = (now - before).norm();
    return change <= tol * std::max(now.norm(), options_.absolute_floor / tol);
  };
  return small(state_.velocity.head<3>(), nu_before_.head<3>(), options_.velocity_tolerance) &&
         small(state_.velocity.tail<3>(), nu_before_.tail<3>(), options_.angular_tolerance);
}

bool PredictorCorrector::needs_new_loads(const Vec6 &external) const {
  const double change = (external - external_).norm();
  return change > options_.force_tolerance * std::max(external.norm(), 1e-300);
}

void PredictorCorrector::accept() {
  if (!in_step_)
    throw std::logic_error("PredictorCorrector::accept before predict");
  Vec6 unused;
  body_->constraint().enforce(t_, w_, unused);
  t_n_ = t_;
  w_n_ = w_;
  state_n_ = state_;
  external_n_ = external_;
  last_ = body_->evaluate(t_n_, state_n_.pose, w_n_, external_n_);
  wdot_n_ = last_.quasi_acceleration;
  in_step_ = false;
}

} // namespace vtank::rbd
