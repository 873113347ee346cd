#include "vtank/maneuver/turning_circle.hpp"

#include "vtank/core/error.hpp"
#include "vtank/core/units.hpp"
#include "vtank/maneuver/imo.hpp"

#include <cmath>

namespace vtank::maneuver {

int side_sign(const std::string &side) {
  if (side == "starboard") {
    return 1;
  }
  if (side == "port") {
    return -1;
  }
  throw InputError("side must be \"starboard\" or \"port\", got \"" + side + "\"");
}

namespace {

/// Rudder order at t = 0, heading crossings every 90° up to the final heading change.
class TurningController final : public Controller {
public:
  TurningController(double delta, int sign, double final_heading)
      : delta_(delta), sign_(sign), final_(final_heading) {}
  void start(Simulation &sim) override {
    sim.record("rudder_order");
    sim.order_rudder(sign_ * delta_);
    const double quarter = units::pi / 2.0;
    for (int k = 1; k * quarter < final_ - 1e-12; ++k) {
      sim.add_event("heading_" + std::to_string(90 * k), EventKind::heading, sign_ * k * quarter,
                    sign_);
    }
    final_id_ = sim.add_event("end", EventKind::heading, sign_ * final_, sign_);
  }
  void on_event(Simulation &sim, int id, const EventRecord &) override {
    if (id == final_id_) {
      sim.stop();
    }
  }

private:
  double delta_;
  int sign_;
  double final_;
  int final_id_ = -1;
};

const EventRecord *find(const std::vector<EventRecord> &events, const std::string &name) {
  for (const auto &e : events) {
    if (e.name == name) {
      return &e;
    }
  }
  return nullptr;
}

double distance(const EventRecord &a, const EventRecord &b) {
  return std::hypot(a.y[ix] - b.y[ix], a.y[iy] - b.y[iy]);
}

/// Events at heading change `deg` (the final event when it ends there).
const EventRecord *at_heading(const std::vector<EventRecord> &events, int deg, double final_deg) {
  if (const auto *e = find(events, "heading_" + std::to_string(deg))) {
    return e;
  }
  return std::abs(final_deg - deg) < 1e-9 ? find(events, "end") : nullptr;
}

} // namespace

TurningCircle::TurningCircle(TurningCircleParams params) : p_(std::move(params)) {
  side_sign(p_.side);
  if (!(p_.rudder_angle > 0.0)) {
    throw InputError("turning_circle '" + p_.common.name + "': rudder_angle must be positive");
  }
  if (p_.heading_change < units::pi / 2.0 - 1e-12) {
    throw InputError("turning_circle '" + p_.common.name +
                     "': heading_change must be at least 90 deg");
  }
}

ManeuverResult TurningCircle::run(const Ship &ship, const SimulationOptions &options) const {
  const Approach ap = make_approach(ship, p_.common);
  const int sign = side_sign(p_.side);
  Simulation sim(ap.model, options, ap.U0, ap.n0);
  TurningController controller(p_.rudder_angle, sign, p_.heading_change);
  sim.run(controller);
  const double final_deg = units::rad_to_deg(p_.heading_change);
  ManeuverResult res = make_result(*this, ap, sim,
                                   {{"rudder_angle_deg", units::rad_to_deg(p_.rudder_angle)},
                                    {"side", p_.side},
                                    {"heading_change_deg", final_deg}});
  const double L = ship.particulars.L;
  const auto &ev = res.events;
  if (const auto *e90 = at_heading(ev, 90, final_deg)) {
    res.add("advance_m", e90->y[ix]);
    res.add("advance_L", e90->y[ix] / L);
    res.add("transfer_m", std::abs(e90->y[iy]));
    res.add("transfer_L", std::abs(e90->y[iy]) / L);
    res.add("time_to_90_s", e90->t);
  }
  if (const auto *e180 = at_heading(ev, 180, final_deg)) {
    res.add("tactical_diameter_m", std::abs(e180->y[iy]));
    res.add("tactical_diameter_L", std::abs(e180->y[iy]) / L);
    res.add("time_to_180_s", e180->t);
  }
  // Steady turning diameter from the last half circle: positions 180° apart.
  for (int deg = static_cast<int>(std::floor(final_deg / 180.0 + 1e-9)) * 180; deg >= 360;
       deg -= 180) {
    const auto *a = at_heading(ev, deg, final_deg);
    const auto *b = at_heading(ev, deg - 180, final_deg);
    if (a && b) {
      res.add("steady_turning_diameter_m", distance(*a, *b));
      res.add("steady_turning_diameter_L", distance(*a, *b) / L);
      break;
    }
  }
  const State &y = sim.y();
  const double U = std::hypot(y[iu], y[iv]);
  res.add("final_time_s", sim.t());
  res.add("steady_speed_ratio", U / ap.U0);
  res.add("steady_speed_mps", U);
  res.add("steady_yaw_rate_degps", units::rad_to_deg(std::abs(y[ir])));
  res.add("steady_r_prime", std::abs(y[ir]) * L / U);
  res.add("steady_drift_angle_deg", units::rad_to_deg(std::atan2(-y[iv], y[iu]) * sign));
  res.add("steady_radius_from_U_over_r_m", U / std::abs(y[ir]));
  res.add("approach_rpm", ap.n0 * 60.0);
  const double max_rudder = ap.model.ship().steering.max_angle;
  if (p_.rudder_angle >= std::min(units::deg_to_rad(35.0), max_rudder) - 1e-9 &&
      res.has_metric("tactical_diameter_L")) {
    res.imo.push_back(
        imo::at_most("turning: advance", res.metric("advance_L"), imo::advance_max_L, "L"));
    res.imo.push_back(imo::at_most("turning: tactical diameter", res.metric("tactical_diameter_L"),
                                   imo::tactical_diameter_max_L, "L"));
  }
  return res;
}

namespace {
class InitialTurningController final : public Controller {
public:
  InitialTurningController(double delta, int sign, double heading)
      : delta_(delta), sign_(sign), heading_(heading) {}
  void start(Simulation &sim) override {
    sim.record("rudder_order");
    sim.order_rudder(sign_ * delta_);
    sim.add_event("end", EventKind::heading, sign_ * heading_, sign_);
  }
  void on_event(Simulation &sim, int, const EventRecord &) override { sim.stop(); }

private:
  double delta_;
  int sign_;
  double heading_;
};
} // namespace

InitialTurning::InitialTurning(InitialTurningParams params) : p_(std::move(params)) {
  side_sign(p_.side);
  if (!(p_.rudder_angle > 0.0) || !(p_.heading_change > 0.0)) {
    throw InputError("initial_turning '" + p_.common.name +
                     "': rudder_angle and heading_change must be positive");
  }
}

ManeuverResult InitialTurning::run(const Ship &ship, const SimulationOptions &options) const {
  const Approach ap = make_approach(ship, p_.common);
  Simulation sim(ap.model, options, ap.U0, ap.n0);
  InitialTurningController controller(p_.rudder_angle, side_sign(p_.side), p_.heading_change);
  sim.run(controller);
  ManeuverResult res = make_result(*this, ap, sim,
                                   {{"rudder_angle_deg", units::rad_to_deg(p_.rudder_angle)},
                                    {"heading_change_deg", units::rad_to_deg(p_.heading_change)},
                                    {"side", p_.side}});
  const double L = ship.particulars.L;
  const State &y = sim.y();
  res.add("time_s", sim.t());
  res.add("track_length_m", y[is]);
  res.add("track_length_L", y[is] / L);
  res.add("advance_m", y[ix]);
  res.add("advance_L", y[ix] / L);
  if (std::abs(p_.rudder_angle - units::deg_to_rad(10.0)) < 1e-9 &&
      std::abs(p_.heading_change - units::deg_to_rad(10.0)) < 1e-9) {
    res.imo.push_back(imo::at_most("initial turning: distance travelled", y[is] / L,
                                   imo::initial_turning_max_L, "L"));
  }
  return res;
}

} // namespace vtank::maneuver
