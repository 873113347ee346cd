/// Runge–Kutta–Munthe-Kaas integrators of a RigidBody (see body_integrators.hpp).
#include "vtank/rbd/body_integrators.hpp"

#include <stdexcept>

namespace vtank::rbd {
namespace {

ChartState chart_origin(const Vec6 &w) {
  ChartState xi = ChartState::Zero();
  xi.tail<6>() = w;
  return xi;
}

Vec6 enforced(const Constraint &constraint, double t, const Vec6 &w) {
  Vec6 we = w, unused;
  constraint.enforce(t, we, unused);
  return we;
}

} // namespace

void BodyRk4::reset(double t, const BodyState &state) {
  const Constraint &constraint = rhs_.body->constraint();
  t_ = t_previous_ = t;
  w_ = enforced(constraint, t, constraint.quasi_velocity(state.pose, state.velocity));
  w_previous_ = w_;
  rhs_.base = state.pose;
  state_ = previous_ = rhs_.state(t, chart_origin(w_));
  rhs_(t, chart_origin(w_), f_start_);
  xi_end_ = chart_origin(w_);
  f_end_ = f_start_;
  f_step_start_ = f_start_;
}

void BodyRk4::step(double h) {
  if (!(h > 0.0))
    throw std::invalid_argument("BodyRk4::step: h must be positive");
  rhs_.base = state_.pose;
  const ChartState &k1 = f_start_;
  ChartState k2, k3, k4, xi;
  // Stage points xi0 + c k with xi0 = (0, 0, w_), built without the zero half.
  const auto stage = [this, &xi](double c, const ChartState &k) -> const ChartState & {
    xi.head<6>() = c * k.head<6>();
    xi.tail<6>() = w_ + c * k.tail<6>();
    return xi;
  };
  rhs_(t_ + 0.5 * h, stage(0.5 * h, k1), k2);
  rhs_(t_ + 0.5 * h, stage(0.5 * h, k2), k3);
  rhs_(t_ + h, stage(h, k3), k4);
  ChartState xi1;
  xi1.head<6>() = (h / 6.0) * (k1.head<6>() + 2.0 * (k2.head<6>() + k3.head<6>()) + k4.head<6>());
  xi1.tail<6>() =
      w_ + (h / 6.0) * (k1.tail<6>() + 2.0 * (k2.tail<6>() + k3.tail<6>()) + k4.tail<6>());
  f_step_start_ = k1;
  previous_ = state_;
  w_previous_ = w_;
  t_previous_ = t_;
  t_ += h;
  rhs_(t_, xi1, f_end_);
  xi_end_ = xi1;
  w_ = enforced(rhs_.body->constraint(), t_, xi1.tail<6>());
  state_ = rhs_.state(t_, xi1);
  // f at the origin of the next chart: same as f_end_ except dtheta/dt = omega there.
  f_start_ = f_end_;
  f_start_.segment<3>(3) = state_.velocity.tail<3>();
}

BodyState BodyRk4::dense(double t) const {
  const double h = t_ - t_previous_;
  if (h == 0.0)
    return state_;
  const double s = (t - t_previous_) / h;
  const double h00 = (1.0 + 2.0 * s) * (1.0 - s) * (1.0 - s);
  const double h10 = s * (1.0 - s) * (1.0 - s);
  const double h01 = s * s * (3.0 - 2.0 * s);
  const double h11 = s * s * (s - 1.0);
  const ChartState xi = h00 * chart_origin(w_previous_) + (h10 * h) * f_step_start_ +
                        h01 * xi_end_ + (h11 * h) * f_end_;
  return rhs_.state(t, xi); // rhs_.base is the base of the last step
}

BodyDopri5::BodyDopri5(const RigidBody &body, AdaptiveOptions options)
    : chart_(std::make_unique<ChartRhs>(ChartRhs{&body, Pose{}, Vec6::Zero()})),
      stepper_(Rhs{chart_.get()}, options) {}

void BodyDopri5::reset(double t, const BodyState &state) {
  const Constraint &constraint = chart_->body->constraint();
  chart_->base = state.pose;
  const Vec6 w = enforced(constraint, t, constraint.quasi_velocity(state.pose, state.velocity));
  stepper_.reset(t, chart_origin(w));
  state_ = previous_ = chart_->state(t, chart_origin(w));
}

bool BodyDopri5::step(double t_limit) {
  if (stepper_.t() == t_limit)
    return false;
  // Re-base lazily, before the step, so that dense() of the last step keeps its chart.
  if (stepper_.y().segment<3>(3).norm() > 0.5) {
    const ChartState xi = stepper_.y();
    chart_->base = chart_->base.plus(Vec3(xi.segment<3>(0)), Vec3(xi.segment<3>(3)));
    const double h = stepper_.next_step();
    if (h > 0.0)
      stepper_.reset(stepper_.t(), chart_origin(xi.tail<6>()), h);
    else
      stepper_.reset(stepper_.t(), chart_origin(xi.tail<6>()));
  }
  previous_ = state_;
  const bool stepped = stepper_.step(t_limit);
  state_ = chart_->state(stepper_.t(), stepper_.y());
  return stepped;
}

} // namespace vtank::rbd
