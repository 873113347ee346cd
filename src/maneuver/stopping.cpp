#include "vtank/maneuver/stopping.hpp"

#include "vtank/core/error.hpp"
#include "vtank/maneuver/imo.hpp"

#include <cmath>

namespace vtank::maneuver {
namespace {

class StoppingController final : public Controller {
public:
  explicit StoppingController(double n_astern) : n_astern_(n_astern) {}
  void start(Simulation &sim) override {
    sim.record("engine_order");
    sim.order_rpm(n_astern_);
    sim.add_event("stopped", EventKind::surge, 0.0, -1);
  }
  void on_event(Simulation &sim, int, const EventRecord &) override { sim.stop(); }

private:
  double n_astern_;
};

} // namespace

Stopping::Stopping(StoppingParams params) : p_(std::move(params)) {
  if (!(p_.astern_rpm_ratio < 0.0)) {
    throw InputError("stopping '" + p_.common.name + "': astern_rpm_ratio must be negative");
  }
}

ManeuverResult Stopping::run(const Ship &ship, const SimulationOptions &options) const {
  for (const auto &prop : ship.propellers) {
    if (!prop.params().open_water->has_four_quadrant()) {
      throw InputError("stopping '" + p_.common.name + "': not available for propeller model '" +
                       prop.params().open_water->type() +
                       "' (astern operation needs four-quadrant data: use a propeller "
                       "open_water of type \"table\" with beta_deg and CT_star)");
    }
  }
  const Approach ap = make_approach(ship, p_.common);
  Simulation sim(ap.model, options, ap.U0, ap.n0);
  StoppingController controller(p_.astern_rpm_ratio * ap.n0);
  sim.run(controller);
  ManeuverResult res = make_result(*this, ap, sim, {{"astern_rpm_ratio", p_.astern_rpm_ratio}});
  const double L = ship.particulars.L;
  const State &y = sim.y();
  res.add("time_to_stop_s", sim.t());
  res.add("track_reach_m", y[is]);
  res.add("track_reach_L", y[is] / L);
  res.add("head_reach_m", y[ix]);
  res.add("head_reach_L", y[ix] / L);
  res.add("lateral_deviation_m", y[iy]);
  res.add("lateral_deviation_L", y[iy] / L);
  res.add("approach_rpm", ap.n0 * 60.0);
  res.imo.push_back(
      imo::at_most("stopping: track reach", y[is] / L, imo::stopping_track_reach_max_L, "L"));
  return res;
}

} // namespace vtank::maneuver
