#pragma once
/// The thesis' second-order implicit body integrator for iterative coupling with a flow solver
/// (../shared/spec/rigid-body.md, "Time integration"): trapezoidal rule on the velocities with
/// the loads re-evaluated inside the step, positions by the trapezoidal rule and orientation by
/// the Rodrigues rotation operator with the mid-step earth angular velocity,
///   w_{n+1}^{i+1} = w_n + dt/2 (dw/dt_n + dw/dt(state^i, loads^i)),
///   T_{n+1} = R(u, |omega_mid| dt) T_n,  r_{n+1} = r_n + dt/2 (v_n + v_{n+1}) (earth axes).
/// In body axes M is constant, so the trapezoidal rule on the velocities is the thesis'
/// trapezoidal rule on the momenta. The first iterate is the explicit-Euler predictor.
/// Use:
/// \code
///   PredictorCorrector pc(body, options);
///   pc.reset(t0, state0, cfd_force(state0));
///   for (each time step) {
///     pc.predict(dt);
///     do { /* move mesh to pc.state(), solve flow */ pc.correct(cfd_force()); }
///     while (!pc.converged());
///     pc.accept();
///   }
/// \endcode
#include "vtank/rbd/rigid_body.hpp"

namespace vtank::rbd {

/// Settings of the coupling iteration (thesis values as defaults where it gives them).
struct CouplingOptions {
  /// Under-relaxation beta per quasi-velocity component: w <- beta w* + (1 - beta) w^i.
  /// Thesis: 0.8 surge, 0.6 sway and heave, 0.95 roll, 0.85 pitch and yaw.
  Vec6 relaxation = Vec6::Ones();
  /// Stabilising added mass A_s (quasi-velocity axes): (M_w + A_s) w^{i+1} = M_w w* + A_s w^i,
  /// the implicit form of under-relaxation (beta = m / (m + a) per DOF for diagonal M).
  Mat6 stabilising_added_mass = Mat6::Zero();
  double velocity_tolerance = 1e-3; ///< |dv|/|v| for convergence (thesis)
  double angular_tolerance = 1e-3;  ///< |d omega|/|omega| for convergence (thesis)
  double absolute_floor = 1e-12;    ///< below this norm [m/s, rad/s] changes count as absolute
  double force_tolerance = 0.5;     ///< re-evaluate the flow forces when |df|/|f| exceeds this
  int kinematic_iterations = 3;     ///< fixed-point passes for nu = G(pose_{n+1}) w (constraints)
};

/// Under-relaxation factor equivalent to an added mass a on a DOF of mass m: m / (m + a).
double relaxation_from_added_mass(double mass, double added_mass);
/// Added mass equivalent to under-relaxation beta in (0, 1]: m (1 - beta) / beta.
double added_mass_from_relaxation(double mass, double beta);

class PredictorCorrector {
public:
  /// The body must outlive the integrator. InputError for relaxation outside (0, 1].
  PredictorCorrector(const RigidBody &body, CouplingOptions options = {});

  /// State at t_n and the external load (body axes at O) acting there; the body's own loads
  /// are evaluated internally.
  void reset(double t, const BodyState &state, const Vec6 &external = Vec6::Zero());
  /// Starts the step to t_n + dt with the explicit predictor; returns the predicted state.
  const BodyState &predict(double dt);
  /// Corrector with the external load at the current iterate; applies the relaxation of the
  /// options and returns the new iterate.
  const BodyState &correct(const Vec6 &external = Vec6::Zero());
  /// Re-applies the last correction with other per-DOF under-relaxation factors.
  const BodyState &relax(const Vec6 &beta);
  /// Whether the last correction changed v and omega by less than the tolerances.
  [[nodiscard]] bool converged() const;
  /// Whether a new external load differs from the last one by more than force_tolerance.
  [[nodiscard]] bool needs_new_loads(const Vec6 &external) const;
  /// Ends the step: the current iterate becomes state n (loads re-evaluated there with the
  /// last external load).
  void accept();

  [[nodiscard]] double t() const { return t_; } ///< t_n, or t_n + dt inside a step
  [[nodiscard]] const BodyState &state() const { return state_; }  ///< current iterate
  [[nodiscard]] const Dynamics &dynamics() const { return last_; } ///< at the last correction
  [[nodiscard]] int iterations() const { return iterations_; }     ///< corrections this step

private:
  void update_pose();
  Vec6 relaxed(const Vec6 &w_star, const Vec6 &w_iterate, const Vec6 &beta) const;

  const RigidBody *body_;
  CouplingOptions options_;
  double t_n_ = 0.0, t_ = 0.0, dt_ = 0.0;
  BodyState state_n_, state_;
  Vec6 w_n_ = Vec6::Zero(), wdot_n_ = Vec6::Zero(), external_n_ = Vec6::Zero();
  Vec6 w_ = Vec6::Zero(), w_before_ = Vec6::Zero(), w_star_ = Vec6::Zero();
  Vec6 nu_before_ = Vec6::Zero(), external_ = Vec6::Zero();
  Dynamics last_{};
  int iterations_ = 0;
  bool in_step_ = false;
};

} // namespace vtank::rbd
