#include "vtank/maneuver/actuator.hpp"

#include <algorithm>
#include <cmath>

namespace vtank::maneuver {

Actuator::Actuator(double initial, double rate, double delay, double limit)
    : rate_(rate), delay_(delay), limit_(limit), commanded_(initial) {
  const double x = std::clamp(initial, -limit_, limit_);
  segments_.push_back(
      {-std::numeric_limits<double>::infinity(), x, x, -std::numeric_limits<double>::infinity()});
  commanded_ = x;
}

const Actuator::Segment &Actuator::segment(double t) const {
  for (auto it = segments_.rbegin(); it != segments_.rend(); ++it) {
    if (it->t_start <= t) {
      return *it;
    }
  }
  return segments_.front();
}

double Actuator::value(double t) const {
  const Segment &s = segment(t);
  if (t >= s.t_arrive) {
    return s.target;
  }
  return s.start + std::copysign(rate_ * (t - s.t_start), s.target - s.start);
}

double Actuator::velocity(double t) const {
  const Segment &s = segment(t);
  return t >= s.t_arrive ? 0.0 : std::copysign(rate_, s.target - s.start);
}

double Actuator::command_at(double t) const { return segment(t).target; }

void Actuator::order(double t, double target) {
  commanded_ = std::clamp(target, -limit_, limit_);
  const double t0 = t + delay_;
  // Orders act in time order; a later order replaces segments that would start after it.
  while (segments_.size() > 1 && segments_.back().t_start >= t0) {
    segments_.pop_back();
  }
  const double x0 = value(t0);
  const double t_arrive = std::isinf(rate_) ? t0 : t0 + std::abs(commanded_ - x0) / rate_;
  segments_.push_back({t0, x0, commanded_, t_arrive});
}

double Actuator::next_kink(double t) const {
  double next = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < segments_.size(); ++i) {
    const Segment &s = segments_[i];
    const double end = i + 1 < segments_.size() ? segments_[i + 1].t_start
                                                : std::numeric_limits<double>::infinity();
    if (s.t_start > t) {
      next = std::min(next, s.t_start);
    }
    if (s.t_arrive > t && s.t_arrive < end) {
      next = std::min(next, s.t_arrive);
    }
  }
  return next;
}

} // namespace vtank::maneuver
