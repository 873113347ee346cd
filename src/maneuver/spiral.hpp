#pragma once
/// Spiral tests: direct (Dieudonné) by time simulation, each rudder angle held until steady, and
/// reverse (Bech) as the steady-turning equilibrium δ(r′) solved directly (Newton on
/// u̇ = v̇ = ṙ = 0), which also gives the unstable branch a Bech test measures with an autopilot.
///
/// ```toml
/// [[maneuvers]]
/// type = "spiral"
/// name = "spiral"
/// rudder_angles_deg = [15, 10, 5, 2, 1, 0, -1, -2, -5, -10, -15, -10, -5, -2, 0, 2, 5, 10, 15]
/// hold_time = 0            # s per angle; 0 = 60 L/U0
///
/// [[maneuvers]]
/// type = "reverse_spiral"
/// name = "reverse_spiral"
/// r_prime = [-0.6, -0.4, -0.2, -0.1, -0.05, 0.0, 0.05, 0.1, 0.2, 0.4, 0.6]
/// ```
#include "vtank/maneuver/maneuver.hpp"

#include <vector>

namespace vtank::maneuver {

/// Direct spiral parameters (rudder angles in rad).
struct SpiralParams {
  ManeuverCommon common;
  std::vector<double> rudder_angles; ///< rad, in test order (down then up shows hysteresis)
  double hold_time = 0.0;            ///< s per angle; 0 = 60 L/U0
};

/// Direct spiral: table of steady r′, yaw rate, speed and drift per rudder angle; loop width
/// (deg) = difference of the rudder angles at which r′ changes sign on the descending and on
/// the ascending branch (0 for a directionally stable ship).
class Spiral final : public Maneuver {
public:
  explicit Spiral(SpiralParams params);
  [[nodiscard]] std::string type() const override { return "spiral"; }
  [[nodiscard]] const ManeuverCommon &common() const override { return p_.common; }
  [[nodiscard]] ManeuverResult run(const Ship &ship,
                                   const SimulationOptions &options) const override;

private:
  SpiralParams p_;
};

/// Reverse spiral parameters.
struct ReverseSpiralParams {
  ManeuverCommon common;
  std::vector<double> r_prime; ///< non-dimensional yaw rates r′ = rL/U, ascending
};

/// Steady-turning equilibrium at the approach revolutions for each r′: rudder angle, speed,
/// drift. Loop width (deg) = rudder-angle range of the unstable branch (dδ/dr′ < 0), 0 if none.
class ReverseSpiral final : public Maneuver {
public:
  explicit ReverseSpiral(ReverseSpiralParams params);
  [[nodiscard]] std::string type() const override { return "reverse_spiral"; }
  [[nodiscard]] const ManeuverCommon &common() const override { return p_.common; }
  [[nodiscard]] ManeuverResult run(const Ship &ship,
                                   const SimulationOptions &options) const override;

private:
  ReverseSpiralParams p_;
};

/// Steady turn at r′ (revolutions n): rudder angle δ (rad), u, v (m/s). RunError if Newton fails.
struct SteadyTurn {
  double delta, u, v;
};
SteadyTurn solve_steady_turn(const ShipModel &model, double r_prime, double n, double U0,
                             SteadyTurn guess);

} // namespace vtank::maneuver
