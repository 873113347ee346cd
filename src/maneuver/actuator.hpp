#pragma once
/// A rate-limited actuator with dead time (steering gear, engine telegraph): its position is a
/// piecewise-linear function of time, known exactly, so the integrator can stop at every kink.
#include <limits>
#include <vector>

namespace vtank::maneuver {

/// Position follows piecewise-constant orders: an order given at t starts to act at t + delay,
/// then the position moves towards the (clamped) target at `rate` and stays there.
class Actuator {
public:
  /// `limit` clamps targets to [−limit, limit]; rate > 0 (infinity = jump).
  Actuator(double initial, double rate, double delay,
           double limit = std::numeric_limits<double>::infinity());
  /// New order at time t (not before the previous order).
  void order(double t, double target);
  /// Position at time t (t not before the first segment).
  [[nodiscard]] double value(double t) const;
  /// Rate of change at t (from the right).
  [[nodiscard]] double velocity(double t) const;
  /// First time > t at which the position's derivative jumps (infinity if none is pending).
  [[nodiscard]] double next_kink(double t) const;
  /// The latest ordered (clamped) target.
  [[nodiscard]] double commanded() const { return commanded_; }
  /// The target in force at time t (the command after the dead time).
  [[nodiscard]] double command_at(double t) const;

private:
  struct Segment {
    double t_start, start, target, t_arrive;
  };
  [[nodiscard]] const Segment &segment(double t) const;
  double rate_, delay_, limit_, commanded_;
  std::vector<Segment> segments_;
};

} // namespace vtank::maneuver
