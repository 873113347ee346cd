#pragma once
/// A complete ship definition: particulars, hull, propellers, rudders, steering gear and engine.
#include "vtank/maneuver/hull_model.hpp"
#include "vtank/maneuver/mmg_rudder.hpp"
#include "vtank/maneuver/particulars.hpp"
#include "vtank/maneuver/propeller.hpp"

#include <limits>
#include <memory>
#include <vector>

namespace vtank::maneuver {

/// Steering gear: the rudder follows its command after a dead time at a limited rate.
struct SteeringGear {
  double max_angle = 35.0 * 3.14159265358979323846 / 180.0; ///< |δ| limit, rad
  double rate = 2.32 * 3.14159265358979323846 / 180.0;      ///< helm rate, rad/s
  double delay = 0.0;                                       ///< dead time, s
};

/// Engine/propeller drive: how the revolutions are set and how fast they may change.
struct Engine {
  enum class Mode { constant, self_propulsion };
  Mode mode = Mode::self_propulsion; ///< self_propulsion: n solves X = 0 at the approach speed
  double n = 0.0;                    ///< rev/s, used in constant mode
  double rate = std::numeric_limits<double>::infinity(); ///< |dn/dt| for rpm orders, rev/s²
};

/// Everything a system-based simulation needs to know about one ship.
struct Ship {
  Particulars particulars;
  std::shared_ptr<const HullModel> hull;
  std::vector<Propeller> propellers;
  std::vector<MmgRudder> rudders;
  SteeringGear steering;
  Engine engine;
  double approach_speed = 0.0; ///< default approach speed U0, m/s

  /// InputError when the pieces do not fit (no hull, rudder pointing at a missing propeller...).
  void validate() const;
};

} // namespace vtank::maneuver
