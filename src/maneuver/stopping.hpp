#pragma once
/// Stopping (crash stop) test (IMO MSC.137(76) 5.3.4): full astern from a steady approach, until
/// the ship is dead in the water (u = 0). Needs a four-quadrant propeller model (a `table` with
/// C_T*(β)); any other open-water model is refused with an InputError before the run.
///
/// ```toml
/// [[maneuvers]]
/// type = "stopping"
/// name = "crash_stop"
/// astern_rpm_ratio = -1.0  # astern revolutions as a fraction of the approach revolutions
/// ```
#include "vtank/maneuver/maneuver.hpp"

namespace vtank::maneuver {

/// Crash-stop parameters.
struct StoppingParams {
  ManeuverCommon common;
  double astern_rpm_ratio = -1.0; ///< n_astern / n_approach (< 0)
};

/// Metrics: track reach (along the path), head reach (along the original course), lateral
/// deviation and time to stop; IMO track reach ≤ 15 L. The engine reverses at Engine::rate.
/// Rudder inflow without propeller slipstream once n ≤ 0 (documented simplification).
class Stopping final : public Maneuver {
public:
  explicit Stopping(StoppingParams params);
  [[nodiscard]] std::string type() const override { return "stopping"; }
  [[nodiscard]] const ManeuverCommon &common() const override { return p_.common; }
  [[nodiscard]] ManeuverResult run(const Ship &ship,
                                   const SimulationOptions &options) const override;

private:
  StoppingParams p_;
};

} // namespace vtank::maneuver
