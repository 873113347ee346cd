#pragma once
/// Rotation-consistent explicit integrators for a RigidBody: Runge–Kutta–Munthe-Kaas.
/// Inside a step the pose is written in local coordinates about a base pose P0,
///   pose = P0.plus(dr, theta),  xi = (dr, theta, w) in R^12,
/// which obey the ordinary ODE dr/dt = R v, dtheta/dt = J_r^-1(theta) omega, dw/dt
/// (rigid_body.hpp), solved with an ordinary Runge–Kutta method and mapped back through Pose::plus,
/// so the orientation stays a unit quaternion to round-off (Munthe-Kaas 1998, BIT 38; Hairer,
/// Lubich & Wanner, "Geometric numerical integration", sec. IV.8).
///   BodyRk4      classic RK4 re-based every step (RKMK4, order 4): long free runs, benchmarks.
///   BodyDopri5   Dormand–Prince 5(4) with error control, dense output and events (re-based when
///                |theta| > 0.5 rad): system-based maneuvers with a RigidBody.
/// Both satisfy the Stepper concept of locate_event (t, t_previous, y, y_previous, dense).
#include "vtank/rbd/ode.hpp"
#include "vtank/rbd/rigid_body.hpp"

#include <memory>

namespace vtank::rbd {

/// Local coordinates (dr_earth, theta_body, w) of a body state about a base pose.
using ChartState = Eigen::Matrix<double, 12, 1>;

/// Right-hand side of the local-coordinate ODE about `base`.
struct ChartRhs {
  const RigidBody *body = nullptr;
  Pose base;
  Vec6 external = Vec6::Zero(); ///< constant extra generalized force (body axes at O)

  void operator()(double t, const ChartState &xi, ChartState &dxi) const {
    // A stage pose: the product of unit quaternions is unit to round-off and lives only
    // inside the step, so it skips the normalisation of Pose::plus (the step result does not).
    Pose pose;
    pose.position = base.position + xi.segment<3>(0);
    pose.orientation = base.orientation * exp_map(Vec3(xi.segment<3>(3)));
    Vec6 nu, wdot;
    body->rates(t, pose, xi.tail<6>(), external, nu, wdot);
    dxi.segment<3>(0) = pose.orientation * Vec3(nu.head<3>());
    dxi.segment<3>(3) = right_jacobian_inverse_times(xi.segment<3>(3), nu.tail<3>());
    dxi.tail<6>() = wdot;
  }
  [[nodiscard]] BodyState state(double t, const ChartState &xi) const {
    return body->consistent_state(t, base.plus(Vec3(xi.segment<3>(0)), Vec3(xi.segment<3>(3))),
                                  xi.tail<6>());
  }
};

/// Fixed-step RKMK4. The body must outlive the integrator.
class BodyRk4 {
public:
  explicit BodyRk4(const RigidBody &body) : rhs_{&body, Pose{}, Vec6::Zero()} {}

  void reset(double t, const BodyState &state);
  /// Advances by h > 0 [s] (4 evaluations of the equations of motion).
  void step(double h);
  /// Extra generalized force held constant from now on (body axes at O).
  void set_external(const Vec6 &external) { rhs_.external = external; }

  [[nodiscard]] double t() const { return t_; }
  [[nodiscard]] const BodyState &y() const { return state_; }
  [[nodiscard]] double t_previous() const { return t_previous_; }
  [[nodiscard]] const BodyState &y_previous() const { return previous_; }
  /// Cubic Hermite in the local coordinates of the last step.
  [[nodiscard]] BodyState dense(double t) const;

private:
  ChartRhs rhs_;
  double t_ = 0.0, t_previous_ = 0.0;
  BodyState state_, previous_;
  Vec6 w_ = Vec6::Zero(), w_previous_ = Vec6::Zero();
  ChartState f_start_ = ChartState::Zero();      // f at the origin of the next chart
  ChartState xi_end_ = ChartState::Zero();       // end of the last step in its chart
  ChartState f_step_start_ = ChartState::Zero(); // f at the start of the last step
  ChartState f_end_ = ChartState::Zero();        // f at xi_end_ in the chart of the last step
};

/// Adaptive Dormand–Prince 5(4) in local coordinates. The body must outlive the integrator.
class BodyDopri5 {
public:
  BodyDopri5(const RigidBody &body, AdaptiveOptions options);

  void reset(double t, const BodyState &state);
  /// One accepted step, never beyond t_limit; false when t() == t_limit.
  bool step(double t_limit);
  void set_external(const Vec6 &external) { chart_->external = external; }

  [[nodiscard]] double t() const { return stepper_.t(); }
  [[nodiscard]] const BodyState &y() const { return state_; }
  [[nodiscard]] double t_previous() const { return stepper_.t_previous(); }
  [[nodiscard]] const BodyState &y_previous() const { return previous_; }
  [[nodiscard]] BodyState dense(double t) const { return chart_->state(t, stepper_.dense(t)); }
  [[nodiscard]] long n_steps() const { return stepper_.n_steps(); }
  [[nodiscard]] long n_rejected() const { return stepper_.n_rejected(); }
  [[nodiscard]] long n_evaluations() const { return stepper_.n_evaluations(); }

private:
  // The stepper holds a reference to the chart through this pointer, so moves are safe.
  struct Rhs {
    const ChartRhs *chart;
    void operator()(double t, const ChartState &xi, ChartState &dxi) const { (*chart)(t, xi, dxi); }
  };
  std::unique_ptr<ChartRhs> chart_;
  DormandPrince54<ChartState, Rhs> stepper_;
  BodyState state_, previous_;
};

} // namespace vtank::rbd
