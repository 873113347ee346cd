#include "vtank/maneuver/simulation.hpp"

#include "vtank/core/error.hpp"
#include "vtank/rbd/ode.hpp"

#include <algorithm>
#include <cmath>

namespace vtank::maneuver {
namespace {

bool crosses(double g0, double g1, int direction) {
  const bool rising = g0 < 0.0 && g1 >= 0.0;
  const bool falling = g0 > 0.0 && g1 <= 0.0;
  return direction > 0 ? rising : direction < 0 ? falling : (rising || falling);
}

} // namespace

Simulation::Simulation(const ShipModel &model, const SimulationOptions &options, double U0,
                       double n0, double delta0)
    : model_(model), options_(options), U0_(U0),
      rudder_(delta0, model.ship().steering.rate, model.ship().steering.delay,
              model.ship().steering.max_angle),
      engine_(n0, model.ship().engine.rate, 0.0) {
  if (!(U0 > 0.0)) {
    throw InputError("approach speed must be positive");
  }
  const double L = model.ship().particulars.L;
  if (options_.max_step <= 0.0) {
    options_.max_step = L / U0;
  }
  if (options_.output_interval <= 0.0) {
    options_.output_interval = L < 50.0 ? 0.5 : 5.0;
  }
  if (options_.max_time <= 0.0) {
    options_.max_time = 400.0 * L / U0;
  }
  y_ = State::Zero();
  y_[iu] = U0;
}

void Simulation::order_rudder(double delta) { rudder_.order(t_, delta); }
void Simulation::order_rpm(double n) { engine_.order(t_, n); }

int Simulation::add_event(std::string name, EventKind kind, double target, int direction,
                          bool once) {
  active_.push_back({next_id_, std::move(name), kind, target, direction, once});
  return next_id_++;
}

void Simulation::remove_event(int id) {
  std::erase_if(active_, [id](const Event &e) { return e.id == id; });
}

void Simulation::record(std::string name) {
  events_.push_back({std::move(name), t_, y_, rudder_.value(t_)});
}

double Simulation::g(const Event &e, const State &y) const {
  switch (e.kind) {
  case EventKind::heading:
    return y[ipsi] - e.target;
  case EventKind::yaw_rate:
    return y[ir] - e.target;
  case EventKind::earth_y_rate:
    return y[iu] * std::sin(y[ipsi]) + y[iv] * std::cos(y[ipsi]) - e.target;
  case EventKind::surge:
    return y[iu] - e.target;
  case EventKind::speed:
    return std::hypot(y[iu], y[iv]) - e.target;
  }
  return 0.0;
}

State Simulation::derivative() const {
  State dydt;
  model_.derivative(y_, rudder_.value(t_), engine_.value(t_), U0_, dydt);
  return dydt;
}

Sample Simulation::make_sample(double t, const State &y) const {
  Sample s;
  s.t = t;
  s.y = y;
  s.delta = rudder_.value(t);
  s.delta_cmd = rudder_.command_at(t);
  s.n = engine_.value(t);
  State dydt;
  model_.derivative(y, s.delta, s.n, U0_, dydt, &s.loads);
  return s;
}

Sample Simulation::sample_now() const { return make_sample(t_, y_); }

namespace {
// The right-hand side as a copy-assignable functor (a lambda's captures are not assignable).
struct Rhs {
  const ShipModel *model;
  const Actuator *rudder;
  const Actuator *engine;
  double U0;
  void operator()(double t, const State &y, State &dydt) const {
    model->derivative(y, rudder->value(t), engine->value(t), U0, dydt);
  }
};
} // namespace

void Simulation::run(Controller &controller) {
  using Stepper = rbd::DormandPrince54<State, Rhs>;
  controller.start(*this);
  rbd::AdaptiveOptions ode;
  ode.rtol = options_.rtol;
  ode.atol = options_.atol;
  ode.max_step = options_.max_step;
  const Rhs rhs{&model_, &rudder_, &engine_, U0_};
  std::optional<Stepper> holder;
  holder.emplace(rhs, ode);
  Stepper *stepper_ptr = &*holder;
  stepper_ptr->reset(t_, y_);
  const auto restart = [&] {
    ode.initial_step = std::min(stepper_ptr->next_step(), options_.max_step);
    holder.emplace(rhs, ode);
    stepper_ptr = &*holder;
    stepper_ptr->reset(t_, y_);
  };
  const double dt_out = options_.output_interval;
  long k_out = 0;
  if (options_.timeseries) {
    samples_.push_back(make_sample(t_, y_));
    k_out = 1;
  }
  int last_fired = -1;
  double last_fired_t = -1.0;
  while (!stopped_) {
    const double t_limit = std::min({rudder_.next_kink(t_), engine_.next_kink(t_),
                                     controller.next_time(t_), options_.max_time});
    if (t_limit <= t_) {
      throw RunError("maneuver did not finish within " + std::to_string(options_.max_time) +
                     " s (increase simulation.max_time)");
    }
    Stepper &stepper = *stepper_ptr;
    stepper.step(t_limit);
    ++n_steps_;
    // Earliest event in (t_previous, t].
    const Event *first = nullptr;
    double t_first = stepper.t();
    for (const Event &e : active_) {
      const double ga = g(e, stepper.y_previous()), gb = g(e, stepper.y());
      if (!crosses(ga, gb, e.direction)) {
        continue;
      }
      const auto te = rbd::locate_event(
          stepper, [&](double, const State &y) { return g(e, y); }, e.direction,
          options_.event_tolerance);
      if (!te || (e.id == last_fired && *te <= last_fired_t + 10.0 * options_.event_tolerance)) {
        continue;
      }
      if (*te <= t_first) {
        t_first = *te;
        first = &e;
      }
    }
    if (options_.timeseries) {
      for (double t_out = double(k_out) * dt_out; t_out <= t_first; t_out = ++k_out * dt_out) {
        samples_.push_back(make_sample(t_out, stepper.dense(t_out)));
      }
    }
    if (first) {
      t_ = t_first;
      y_ = stepper.dense(t_first);
      const Event e = *first;
      if (e.once) {
        remove_event(e.id);
      }
      last_fired = e.id;
      last_fired_t = t_;
      EventRecord rec{e.name, t_, y_, rudder_.value(t_)};
      events_.push_back(rec);
      controller.on_event(*this, e.id, rec);
      if (options_.timeseries) {
        samples_.push_back(make_sample(t_, y_));
      }
      restart();
      continue;
    }
    t_ = stepper.t();
    y_ = stepper.y();
    if (t_ >= controller.next_time(stepper.t_previous())) {
      controller.on_time(*this, t_);
      restart();
    }
    if (t_ >= options_.max_time && !stopped_) {
      throw RunError("maneuver did not finish within " + std::to_string(options_.max_time) +
                     " s (increase simulation.max_time)");
    }
  }
}

} // namespace vtank::maneuver
