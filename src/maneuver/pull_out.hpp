#pragma once
/// Pull-out test (ITTC 7.5-04-02-01): from a steady turn the rudder returns to midships; the yaw
/// rate of a directionally stable ship decays to zero, an unstable one keeps a residual rate.
///
/// ```toml
/// [[maneuvers]]
/// type = "pull_out"
/// name = "pull_out_starboard"
/// rudder_angle_deg = 20        # deg
/// side = "starboard"
/// ```
#include "vtank/maneuver/maneuver.hpp"

namespace vtank::maneuver {

/// Pull-out parameters (rad, s).
struct PullOutParams {
  ManeuverCommon common;
  double rudder_angle = 20.0 * 3.14159265358979323846 / 180.0;
  std::string side = "starboard";
  double turn_time = 0.0;     ///< s of turning before the pull-out; 0 = 60 L/U0
  double pull_out_time = 0.0; ///< s after the rudder returns; 0 = 40 L/U0
};

/// Metrics: r′ and yaw rate of the steady turn, residual yaw rate at the end, their ratio.
class PullOut final : public Maneuver {
public:
  explicit PullOut(PullOutParams params);
  [[nodiscard]] std::string type() const override { return "pull_out"; }
  [[nodiscard]] const ManeuverCommon &common() const override { return p_.common; }
  [[nodiscard]] ManeuverResult run(const Ship &ship,
                                   const SimulationOptions &options) const override;

private:
  PullOutParams p_;
};

} // namespace vtank::maneuver
