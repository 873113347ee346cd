#include "vtank/maneuver/schedule.hpp"

#include "vtank/core/error.hpp"
#include "vtank/core/units.hpp"

#include <algorithm>
#include <cmath>

namespace vtank::maneuver {
namespace {

class ScheduleController final : public Controller {
public:
  explicit ScheduleController(const ScheduleParams &p) : p_(p) {}
  void start(Simulation &sim) override { apply(sim, 0.0); }
  void on_event(Simulation &, int, const EventRecord &) override {}
  [[nodiscard]] double next_time(double t) const override {
    double next = p_.duration;
    for (const auto *times : {&p_.rudder_times, &p_.rpm_times}) {
      for (double ti : *times) {
        if (ti > t) {
          next = std::min(next, ti);
        }
      }
    }
    return next;
  }
  void on_time(Simulation &sim, double t) override {
    if (t >= p_.duration) {
      sim.stop();
      return;
    }
    apply(sim, t);
  }

private:
  void apply(Simulation &sim, double t) {
    for (std::size_t i = 0; i < p_.rudder_times.size(); ++i) {
      if (p_.rudder_times[i] == t) {
        sim.order_rudder(p_.rudder_angles[i]);
        sim.record("rudder_order");
      }
    }
    for (std::size_t i = 0; i < p_.rpm_times.size(); ++i) {
      if (p_.rpm_times[i] == t) {
        sim.order_rpm(p_.rpm[i]);
        sim.record("rpm_order");
      }
    }
  }
  const ScheduleParams &p_;
};

void check_times(const std::vector<double> &t, const std::vector<double> &v, const char *what,
                 const std::string &name) {
  if (t.size() != v.size()) {
    throw InputError("schedule '" + name + "': " + what + " times and values differ in length");
  }
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < 0.0 || (i > 0 && !(t[i] > t[i - 1]))) {
      throw InputError("schedule '" + name + "': " + what +
                       " times must be >= 0 and strictly increasing");
    }
  }
}

} // namespace

Schedule::Schedule(ScheduleParams params) : p_(std::move(params)) {
  if (!(p_.duration > 0.0)) {
    throw InputError("schedule '" + p_.common.name + "': duration must be positive");
  }
  check_times(p_.rudder_times, p_.rudder_angles, "rudder", p_.common.name);
  check_times(p_.rpm_times, p_.rpm, "rpm", p_.common.name);
}

ManeuverResult Schedule::run(const Ship &ship, const SimulationOptions &options) const {
  for (double n : p_.rpm) {
    if (n <= 0.0) {
      for (const auto &prop : ship.propellers) {
        if (!prop.params().open_water->has_four_quadrant()) {
          throw InputError("schedule '" + p_.common.name +
                           "': rpm <= 0 not available for "
                           "propeller model '" +
                           prop.params().open_water->type() + "' (needs four-quadrant data)");
        }
      }
    }
  }
  const Approach ap = make_approach(ship, p_.common);
  SimulationOptions opt = options;
  opt.max_time = std::max(opt.max_time, 1.01 * p_.duration);
  Simulation sim(ap.model, opt, ap.U0, ap.n0);
  ScheduleController controller(p_);
  sim.run(controller);
  std::vector<double> deg;
  for (double a : p_.rudder_angles) {
    deg.push_back(units::rad_to_deg(a));
  }
  std::vector<double> rpm;
  for (double n : p_.rpm) {
    rpm.push_back(n * 60.0);
  }
  ManeuverResult res = make_result(*this, ap, sim,
                                   {{"duration_s", p_.duration},
                                    {"rudder_times_s", p_.rudder_times},
                                    {"rudder_angles_deg", deg},
                                    {"rpm_times_s", p_.rpm_times},
                                    {"rpm", rpm}});
  const State &y = sim.y();
  res.add("final_heading_deg", units::rad_to_deg(y[ipsi]));
  res.add("final_x_m", y[ix]);
  res.add("final_y_m", y[iy]);
  res.add("track_length_m", y[is]);
  double r_max = 0.0, U_min = 1e300;
  for (const auto &s : res.samples) {
    r_max = std::max(r_max, std::abs(s.y[ir]));
    U_min = std::min(U_min, std::hypot(s.y[iu], s.y[iv]));
  }
  if (!res.samples.empty()) {
    res.add("max_yaw_rate_degps", units::rad_to_deg(r_max));
    res.add("min_speed_mps", U_min);
  }
  res.add("approach_rpm", ap.n0 * 60.0);
  return res;
}

} // namespace vtank::maneuver
