#include "vtank/maneuver/zigzag.hpp"

#include "vtank/core/error.hpp"
#include "vtank/core/units.hpp"
#include "vtank/maneuver/imo.hpp"
#include "vtank/maneuver/turning_circle.hpp"

#include <algorithm>
#include <cmath>

namespace vtank::maneuver {
namespace {

/// Executes at alternating heading crossings; ends at the heading extreme after the last one.
class ZigzagController final : public Controller {
public:
  ZigzagController(double a, double b, int sign, int executes)
      : a_(a), b_(b), sign_(sign), executes_(executes) {}
  void start(Simulation &sim) override {
    sim.record("execute_1");
    sim.order_rudder(sign_ * a_);
    side_ = sign_;
    done_ = 1;
    next_execute_ = sim.add_event("execute_2", EventKind::heading, side_ * b_, side_);
    sim.add_event("heading_extreme", EventKind::yaw_rate, 0.0, 0, false);
    sim.add_event("lateral_extreme", EventKind::earth_y_rate, 0.0, 0, false);
  }
  void on_event(Simulation &sim, int id, const EventRecord &e) override {
    if (id == next_execute_) {
      ++done_;
      side_ = -side_;
      sim.order_rudder(side_ * a_);
      if (done_ < executes_) {
        next_execute_ = sim.add_event("execute_" + std::to_string(done_ + 1), EventKind::heading,
                                      side_ * b_, side_);
      } else {
        next_execute_ = -1;
      }
      return;
    }
    // The run ends at the heading extreme that follows the last execute.
    if (e.name == "heading_extreme" && next_execute_ < 0 && done_ == executes_ &&
        e.y[ipsi] * -side_ > 0.0) {
      sim.stop();
    }
  }

private:
  double a_, b_;
  int sign_, executes_;
  int side_ = 1, done_ = 0, next_execute_ = -1;
};

} // namespace

Zigzag::Zigzag(ZigzagParams params) : p_(std::move(params)) {
  side_sign(p_.side);
  if (!(p_.rudder_angle > 0.0) || !(heading_angle() > 0.0)) {
    throw InputError("zigzag '" + p_.common.name +
                     "': rudder_angle and heading_angle must be positive");
  }
  if (p_.executes < 2) {
    throw InputError("zigzag '" + p_.common.name + "': executes must be at least 2");
  }
}

ManeuverResult Zigzag::run(const Ship &ship, const SimulationOptions &options) const {
  const Approach ap = make_approach(ship, p_.common);
  const int sign = side_sign(p_.side);
  const double a = p_.rudder_angle, b = heading_angle();
  Simulation sim(ap.model, options, ap.U0, ap.n0);
  ZigzagController controller(a, b, sign, p_.executes);
  sim.run(controller);
  ManeuverResult res = make_result(*this, ap, sim,
                                   {{"rudder_angle_deg", units::rad_to_deg(a)},
                                    {"heading_angle_deg", units::rad_to_deg(b)},
                                    {"side", p_.side},
                                    {"executes", p_.executes}});
  const double L = ship.particulars.L;
  const double t_scale = ap.U0 / L;
  std::vector<const EventRecord *> executes, extremes;
  double max_lateral = 0.0;
  for (const auto &e : res.events) {
    if (e.name.rfind("execute_", 0) == 0) {
      executes.push_back(&e);
    } else if (e.name == "heading_extreme" && executes.size() >= 2) {
      extremes.push_back(&e); // extremes before the second execute are not overshoots
    } else if (e.name == "lateral_extreme") {
      max_lateral = std::max(max_lateral, std::abs(e.y[iy]));
    }
  }
  max_lateral = std::max(max_lateral, std::abs(sim.y()[iy]));
  if (executes.size() >= 2) {
    res.add("initial_turning_time_s", executes[1]->t);
    res.add("initial_turning_time_nd", executes[1]->t * t_scale);
  }
  for (std::size_t k = 0; k < extremes.size() && k + 1 < executes.size(); ++k) {
    const double overshoot = units::rad_to_deg(std::abs(extremes[k]->y[ipsi]) - b);
    const std::string tag = std::to_string(k + 1);
    res.add(k == 0   ? "first_overshoot_deg"
            : k == 1 ? "second_overshoot_deg"
                     : "overshoot_" + tag + "_deg",
            overshoot);
    res.add("time_to_check_yaw_" + tag + "_s", extremes[k]->t - executes[k + 1]->t);
    res.add("time_of_extreme_" + tag + "_nd", extremes[k]->t * t_scale);
  }
  if (!extremes.empty()) {
    res.add("reach_time_s", extremes[0]->t);
    res.add("reach_time_nd", extremes[0]->t * t_scale);
  }
  if (executes.size() >= 4) {
    res.add("period_s", executes[3]->t - executes[1]->t);
    res.add("period_nd", (executes[3]->t - executes[1]->t) * t_scale);
  }
  res.add("max_lateral_deviation_m", max_lateral);
  res.add("max_lateral_deviation_L", max_lateral / L);
  res.add("approach_rpm", ap.n0 * 60.0);

  const double LV = imo::full_scale_L_over_V(L, ap.U0, ship.particulars.scale);
  res.add("full_scale_L_over_V_s", LV);
  const auto is_deg = [](double x, double deg) {
    return std::abs(x - units::deg_to_rad(deg)) < 1e-9;
  };
  if (is_deg(a, 10.0) && is_deg(b, 10.0)) {
    if (res.has_metric("first_overshoot_deg")) {
      res.imo.push_back(imo::at_most("10/10 zigzag: first overshoot",
                                     res.metric("first_overshoot_deg"),
                                     imo::zz10_first_overshoot_limit_deg(LV), "deg"));
    }
    if (res.has_metric("second_overshoot_deg")) {
      res.imo.push_back(imo::at_most("10/10 zigzag: second overshoot",
                                     res.metric("second_overshoot_deg"),
                                     imo::zz10_second_overshoot_limit_deg(LV), "deg"));
    }
  } else if (is_deg(a, 20.0) && is_deg(b, 20.0) && res.has_metric("first_overshoot_deg")) {
    res.imo.push_back(imo::at_most("20/20 zigzag: first overshoot",
                                   res.metric("first_overshoot_deg"),
                                   imo::zz20_first_overshoot_max_deg, "deg"));
  }
  return res;
}

} // namespace vtank::maneuver
