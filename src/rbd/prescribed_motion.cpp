/// Prescribed motions (see prescribed_motion.hpp).
#include "vtank/rbd/prescribed_motion.hpp"

#include "vtank/core/error.hpp"

#include <cmath>
#include <string>

namespace vtank::rbd {

HarmonicMotion::HarmonicMotion(int component, double amplitude, double omega, const Vec6 &base)
    : component_(component), amplitude_(amplitude), omega_(omega), base_(base) {
  if (component < 0 || component > 5)
    throw InputError("harmonic motion: component must be 0..5, got " + std::to_string(component));
  if (!std::isfinite(amplitude) || !(omega >= 0.0) || !std::isfinite(omega))
    throw InputError("harmonic motion: amplitude must be finite and omega >= 0");
}

void HarmonicMotion::evaluate(double t, Vec6 &rate, Vec6 &acceleration) const {
  rate = base_;
  acceleration.setZero();
  rate(component_) += amplitude_ * omega_ * std::cos(omega_ * t);
  acceleration(component_) = -amplitude_ * omega_ * omega_ * std::sin(omega_ * t);
}

HarmonicMotion pure_sway(double speed, double amplitude, double omega) {
  Vec6 base = Vec6::Zero();
  base(0) = speed;
  return HarmonicMotion(1, amplitude, omega, base);
}

HarmonicMotion pure_yaw(double speed, double yaw_amplitude, double omega) {
  Vec6 base = Vec6::Zero();
  base(0) = speed;
  return HarmonicMotion(5, yaw_amplitude, omega, base);
}

HarmonicMotion forced_heave(double amplitude, double omega) {
  return HarmonicMotion(2, amplitude, omega);
}

HarmonicMotion forced_roll(double amplitude, double omega) {
  return HarmonicMotion(3, amplitude, omega);
}

ConstantVelocity circular_motion(double speed, double drift, double yaw_rate) {
  Vec6 w = Vec6::Zero();
  w(0) = speed * std::cos(drift);
  w(1) = speed * std::sin(drift);
  w(5) = yaw_rate;
  return ConstantVelocity(w);
}

FunctionMotion::FunctionMotion(Function function) : function_(std::move(function)) {
  if (!function_)
    throw InputError("function motion: empty function");
}

} // namespace vtank::rbd
