#include "vtank/maneuver/maneuver.hpp"

#include "vtank/core/error.hpp"

namespace vtank::maneuver {

double ManeuverResult::metric(const std::string &metric_name) const {
  for (const auto &m : metrics) {
    if (m.name == metric_name) {
      return m.value;
    }
  }
  throw RunError("maneuver '" + name + "' has no metric '" + metric_name + "'");
}

bool ManeuverResult::has_metric(const std::string &metric_name) const {
  for (const auto &m : metrics) {
    if (m.name == metric_name) {
      return true;
    }
  }
  return false;
}

namespace {
Ship with_overrides(Ship ship, const ManeuverCommon &common) {
  if (common.helm_rate) {
    ship.steering.rate = *common.helm_rate;
  }
  if (common.rpm) {
    ship.engine.mode = Engine::Mode::constant;
    ship.engine.n = *common.rpm;
  }
  return ship;
}
} // namespace

Approach make_approach(const Ship &ship, const ManeuverCommon &common) {
  ShipModel model(with_overrides(ship, common));
  const double U0 = common.approach_speed ? *common.approach_speed : ship.approach_speed;
  if (!(U0 > 0.0)) {
    throw InputError("maneuver '" + common.name +
                     "': approach speed must be positive (set ship.approach_speed or "
                     "approach_speed)");
  }
  const Engine &engine = model.ship().engine;
  const double n0 =
      engine.mode == Engine::Mode::constant ? engine.n : model.self_propulsion_rpm(U0);
  return {std::move(model), U0, n0};
}

ManeuverResult make_result(const Maneuver &maneuver, const Approach &approach, Simulation &sim,
                           nlohmann::json parameters) {
  ManeuverResult r;
  r.name = maneuver.common().name;
  r.type = maneuver.type();
  r.parameters = std::move(parameters);
  r.U0 = approach.U0;
  r.n0 = approach.n0;
  r.events = sim.events();
  r.samples = sim.samples();
  r.n_steps = sim.n_steps();
  return r;
}

} // namespace vtank::maneuver
