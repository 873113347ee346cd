#pragma once
/// Arbitrary rudder and revolution orders at given times (the steering gear and engine follow
/// at their rates).
///
/// ```toml
/// [[maneuvers]]
/// type = "schedule"
/// name = "custom"
/// duration = 120           # s
/// rudder_times = [0, 30, 60]
/// rudder_angles_deg = [10, -10, 0]   # deg
/// rpm_times = []
/// rpm_values = []          # rpm
/// ```
#include "vtank/maneuver/maneuver.hpp"

#include <vector>

namespace vtank::maneuver {

/// Schedule parameters (s, rad, rev/s).
struct ScheduleParams {
  ManeuverCommon common;
  double duration = 0.0;
  std::vector<double> rudder_times, rudder_angles;
  std::vector<double> rpm_times, rpm;
};

/// Runs the orders; metrics: final heading, position, maximum |yaw rate|, minimum speed.
class Schedule final : public Maneuver {
public:
  explicit Schedule(ScheduleParams params);
  [[nodiscard]] std::string type() const override { return "schedule"; }
  [[nodiscard]] const ManeuverCommon &common() const override { return p_.common; }
  [[nodiscard]] ManeuverResult run(const Ship &ship,
                                   const SimulationOptions &options) const override;

private:
  ScheduleParams p_;
};

} // namespace vtank::maneuver
