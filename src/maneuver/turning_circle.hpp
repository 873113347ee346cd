#pragma once
/// Turning circle (ITTC 7.5-04-02-01; IMO MSC.137(76) 5.3.1) and initial turning test (5.3.2).
///
/// ```toml
/// [[maneuvers]]
/// type = "turning_circle"
/// name = "turning_35_starboard"
/// rudder_angle_deg = 35        # deg
/// side = "starboard"
/// heading_change_deg = 540     # deg, run until this heading change
/// ```
#include "vtank/maneuver/maneuver.hpp"

namespace vtank::maneuver {

/// +1 for "starboard", −1 for "port" (InputError otherwise).
int side_sign(const std::string &side);

/// Parameters of a turning circle (SI: rad).
struct TurningCircleParams {
  ManeuverCommon common;
  double rudder_angle = 35.0 * 3.14159265358979323846 / 180.0; ///< |δ|, rad
  std::string side = "starboard";
  double heading_change = 540.0 * 3.14159265358979323846 / 180.0; ///< rad, ≥ 90°
};

/// Rudder to ±δ from a steady straight approach; heading crossings every 90° are located
/// exactly. Metrics: advance and transfer (at 90°), tactical diameter (transfer at 180°), times to
/// 90°/180°, steady turning diameter (distance between the positions 180° apart in the last full
/// half circle), steady speed ratio, yaw rate, r′ and drift angle at the end.
class TurningCircle final : public Maneuver {
public:
  explicit TurningCircle(TurningCircleParams params);
  [[nodiscard]] std::string type() const override { return "turning_circle"; }
  [[nodiscard]] const ManeuverCommon &common() const override { return p_.common; }
  [[nodiscard]] ManeuverResult run(const Ship &ship,
                                   const SimulationOptions &options) const override;

private:
  TurningCircleParams p_;
};

/// Parameters of the initial turning test.
struct InitialTurningParams {
  ManeuverCommon common;
  double rudder_angle = 10.0 * 3.14159265358979323846 / 180.0;   ///< rad
  double heading_change = 10.0 * 3.14159265358979323846 / 180.0; ///< rad
  std::string side = "starboard";
};

/// Rudder to 10°; distance travelled (along the track) and advance when the heading has changed
/// by 10° (IMO: ≤ 2.5 L, assessed here on the track length).
class InitialTurning final : public Maneuver {
public:
  explicit InitialTurning(InitialTurningParams params);
  [[nodiscard]] std::string type() const override { return "initial_turning"; }
  [[nodiscard]] const ManeuverCommon &common() const override { return p_.common; }
  [[nodiscard]] ManeuverResult run(const Ship &ship,
                                   const SimulationOptions &options) const override;

private:
  InitialTurningParams p_;
};

} // namespace vtank::maneuver
