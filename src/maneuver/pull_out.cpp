#include "vtank/maneuver/pull_out.hpp"

#include "vtank/core/error.hpp"
#include "vtank/core/units.hpp"
#include "vtank/maneuver/turning_circle.hpp"

#include <cmath>

namespace vtank::maneuver {
namespace {

class PullOutController final : public Controller {
public:
  PullOutController(double delta, double t_turn, double t_end)
      : delta_(delta), t_turn_(t_turn), t_end_(t_end) {}
  void start(Simulation &sim) override {
    sim.record("rudder_order");
    sim.order_rudder(delta_);
  }
  void on_event(Simulation &, int, const EventRecord &) override {}
  [[nodiscard]] double next_time(double t) const override { return t < t_turn_ ? t_turn_ : t_end_; }
  void on_time(Simulation &sim, double t) override {
    if (t < t_end_) {
      sim.record("pull_out");
      sim.order_rudder(0.0);
    } else {
      sim.stop();
    }
  }

private:
  double delta_, t_turn_, t_end_;
};

} // namespace

PullOut::PullOut(PullOutParams params) : p_(std::move(params)) {
  side_sign(p_.side);
  if (!(p_.rudder_angle > 0.0) || p_.turn_time < 0.0 || p_.pull_out_time < 0.0) {
    throw InputError("pull_out '" + p_.common.name +
                     "': rudder_angle > 0 and non-negative times required");
  }
}

ManeuverResult PullOut::run(const Ship &ship, const SimulationOptions &options) const {
  const Approach ap = make_approach(ship, p_.common);
  const double L = ship.particulars.L;
  const double t_turn = p_.turn_time > 0.0 ? p_.turn_time : 30.0 * L / ap.U0;
  const double t_end = t_turn + (p_.pull_out_time > 0.0 ? p_.pull_out_time : 40.0 * L / ap.U0);
  SimulationOptions opt = options;
  opt.max_time = std::max(opt.max_time, 1.01 * t_end);
  Simulation sim(ap.model, opt, ap.U0, ap.n0);
  const int sign = side_sign(p_.side);
  PullOutController controller(sign * p_.rudder_angle, t_turn, t_end);
  sim.run(controller);
  ManeuverResult res = make_result(*this, ap, sim,
                                   {{"rudder_angle_deg", units::rad_to_deg(p_.rudder_angle)},
                                    {"side", p_.side},
                                    {"turn_time_s", t_turn},
                                    {"pull_out_time_s", t_end - t_turn}});
  const EventRecord &pull = res.events.back();
  const auto r_prime = [L](const State &y) { return y[ir] * L / std::hypot(y[iu], y[iv]); };
  const State &y = sim.y();
  res.add("turn_r_prime", sign * r_prime(pull.y));
  res.add("turn_yaw_rate_degps", units::rad_to_deg(sign * pull.y[ir]));
  res.add("residual_r_prime", sign * r_prime(y));
  res.add("residual_yaw_rate_degps", units::rad_to_deg(sign * y[ir]));
  res.add("residual_ratio", y[ir] / pull.y[ir]);
  res.add("approach_rpm", ap.n0 * 60.0);
  return res;
}

} // namespace vtank::maneuver
