#include "vtank/fv/time_state.hpp"

#include "vtank/core/error.hpp"
#include "vtank/linalg/solver_options.hpp"

#include <algorithm>

namespace vtank::fv {

const std::vector<std::string> &TimeState::scheme_names() {
  static const std::vector<std::string> names{"euler", "bdf2", "crank_nicolson", "steady"};
  return names;
}

TimeState::TimeState(double start_time, double dt, std::string scheme)
    : time_(start_time), dt_(dt), dt_old_(dt), scheme_(std::move(scheme)) {
  const auto &n = scheme_names();
  if (std::find(n.begin(), n.end(), scheme_) == n.end()) {
    throw InputError(SourceLocation{"", 0, "time.scheme"},
                     "unknown time scheme '" + scheme_ +
                         "' (valid: euler, bdf2, crank_nicolson, steady; did you mean '" +
                         linalg::nearest_name(scheme_, n) + "'?)");
  }
  set_dt(dt);
}

void TimeState::set_dt(double dt) {
  if (!(dt > 0.0))
    throw InputError(SourceLocation{"", 0, "time.dt"}, "time step must be > 0");
  dt_ = dt;
}

void TimeState::restore(double time, int step, double dt, double last_dt, double dt_old) {
  if (step < 0)
    throw InputError(SourceLocation{"", 0, "time.step"}, "step count must be >= 0");
  set_dt(dt);
  time_ = time;
  step_ = step;
  last_dt_ = last_dt;
  dt_old_ = dt_old;
}

void TimeState::advance() {
  if (step_ > 0)
    dt_old_ = last_dt_;
  last_dt_ = dt_;
  time_ += dt_;
  ++step_;
}

TimeState::Coefficients TimeState::coefficients() const {
  if (scheme_ == "steady")
    return {0.0, 0.0, 0.0};
  if (scheme_ == "bdf2" && step_ >= 2) {
    const double r = dt_ / dt_old_;
    return {(1.0 + 2.0 * r) / ((1.0 + r) * dt_), -(1.0 + r) / dt_, r * r / ((1.0 + r) * dt_)};
  }
  return {1.0 / dt_, -1.0 / dt_, 0.0};
}

void TimeState::store_volumes(std::span<const double> v) {
  v_old_old_ = v_old_.empty() ? std::vector<double>(v.begin(), v.end()) : v_old_;
  v_old_.assign(v.begin(), v.end());
}

std::vector<double> TimeState::mesh_flux(std::span<const double> swept_now,
                                         std::span<const double> swept_old) const {
  const auto c = coefficients();
  std::vector<double> out(swept_now.size());
  for (std::size_t j = 0; j < out.size(); ++j) {
    out[j] = c.c0 * swept_now[j] - (c.c2 != 0.0 ? c.c2 * swept_old[j] : 0.0);
  }
  return out;
}

} // namespace vtank::fv
