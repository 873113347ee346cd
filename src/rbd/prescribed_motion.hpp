#pragma once
/// Prescribed motions of constrained degrees of freedom as functions of time, given as
/// quasi-velocities w (see constraint.hpp): translation velocity of O in the constraint's
/// translation axes and rotation rates (Euler rates dphi, dtheta, dpsi for RotationAxes::euler).
/// Positions follow by integrating the rates from the initial pose; start consistent (e.g. at
/// the mean position of an oscillation, as the formulas below assume).
#include "vtank/core/types.hpp"

#include <functional>

namespace vtank::rbd {

class PrescribedMotion {
public:
  virtual ~PrescribedMotion() = default;
  /// Quasi-velocity w(t) and dw/dt of all six components (only prescribed ones are used).
  virtual void evaluate(double t, Vec6 &rate, Vec6 &acceleration) const = 0;
};

/// w = constant (towing at constant speed, static drift, steady heel, a fixed body).
class ConstantVelocity final : public PrescribedMotion {
public:
  explicit ConstantVelocity(const Vec6 &rate = Vec6::Zero()) : rate_(rate) {}
  void evaluate(double, Vec6 &rate, Vec6 &acceleration) const override {
    rate = rate_;
    acceleration.setZero();
  }

private:
  Vec6 rate_;
};

/// One component oscillates about a constant base: w_k = base_k + a omega cos(omega t), i.e.
/// coordinate_k = base_k t + a sin(omega t). Pure sway (k = 1, translation axes earth), forced
/// heave (k = 2), forced roll (k = 3, Euler rates) or pitch (k = 4).
class HarmonicMotion final : public PrescribedMotion {
public:
  /// amplitude [m or rad], omega [rad/s], component 0..5, base quasi-velocity (e.g. towing).
  HarmonicMotion(int component, double amplitude, double omega, const Vec6 &base = Vec6::Zero());
  void evaluate(double t, Vec6 &rate, Vec6 &acceleration) const override;

private:
  int component_;
  double amplitude_, omega_;
  Vec6 base_;
};

/// PMM pure sway at towing speed U: earth axes, x = U t, y = a sin(omega t), fixed heading.
HarmonicMotion pure_sway(double speed, double amplitude, double omega);
/// PMM pure yaw (horizontal axes): u = U, v = 0 (no drift along the path),
/// psi = psi_a sin(omega t).
HarmonicMotion pure_yaw(double speed, double yaw_amplitude, double omega);
/// Forced heave z = a sin(omega t) (earth or horizontal axes).
HarmonicMotion forced_heave(double amplitude, double omega);
/// Forced roll phi = a sin(omega t) (Euler rates).
HarmonicMotion forced_roll(double amplitude, double omega);

/// Circular motion with drift (rotating-arm test), horizontal axes: u = U cos(beta),
/// v = U sin(beta) (v to port, so beta > 0 means the flow comes from port; MMG's
/// beta = atan(-v_stbd/u) is the same angle), dpsi/dt = r [rad/s]; radius of the path of O
/// U / |r|.
ConstantVelocity circular_motion(double speed, double drift, double yaw_rate);

/// User-defined w(t), dw/dt(t).
class FunctionMotion final : public PrescribedMotion {
public:
  using Function = std::function<void(double t, Vec6 &rate, Vec6 &acceleration)>;
  explicit FunctionMotion(Function function);
  void evaluate(double t, Vec6 &rate, Vec6 &acceleration) const override {
    function_(t, rate, acceleration);
  }

private:
  Function function_;
};

} // namespace vtank::rbd
