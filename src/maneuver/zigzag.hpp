#pragma once
/// Zigzag a/b test (ITTC 7.5-04-02-01; IMO MSC.137(76) 5.3.3): the rudder is reversed exactly
/// when the heading change crosses ±b (event location on the dense output).
///
/// ```toml
/// [[maneuvers]]
/// type = "zigzag"
/// name = "zigzag_10_10_starboard"
/// rudder_angle_deg = 10        # deg, a
/// heading_angle_deg = 10       # deg, b (default: a)
/// side = "starboard"       # first rudder
/// executes = 5             # rudder orders including the first
/// ```
#include "vtank/maneuver/maneuver.hpp"

#include <optional>

namespace vtank::maneuver {

/// Parameters of a zigzag (SI: rad).
struct ZigzagParams {
  ManeuverCommon common;
  double rudder_angle = 10.0 * 3.14159265358979323846 / 180.0; ///< a, rad
  std::optional<double> heading_angle;                         ///< b, rad (default a)
  std::string side = "starboard";                              ///< first rudder side
  int executes = 5; ///< number of rudder orders including the first (≥ 2)
};

/// Metrics: overshoot angles k = 1, 2, ... (heading extreme beyond ±b after execute k + 1),
/// initial turning time (rudder order to the second execute), times to check yaw (execute to the
/// following heading extreme), reach time (rudder order to the first heading extreme), period
/// (second to fourth execute: one full cycle), maximum lateral deviation; t′ = t U0/L too.
class Zigzag final : public Maneuver {
public:
  explicit Zigzag(ZigzagParams params);
  [[nodiscard]] std::string type() const override { return "zigzag"; }
  [[nodiscard]] const ManeuverCommon &common() const override { return p_.common; }
  [[nodiscard]] ManeuverResult run(const Ship &ship,
                                   const SimulationOptions &options) const override;
  [[nodiscard]] double heading_angle() const {
    return p_.heading_angle ? *p_.heading_angle : p_.rudder_angle;
  }

private:
  ZigzagParams p_;
};

} // namespace vtank::maneuver
