#pragma once
/// ODE integrators for system-based simulation (contract A): adaptive Dormand–Prince 5(4) with
/// dense output, classic fixed-step Runge–Kutta 4 with Hermite dense output, and event location
/// on the dense output. Header-only templates on the state type (an Eigen column vector, fixed
/// size or Eigen::VectorXd) and on the right-hand-side callable; no heap allocation per step for
/// fixed-size states.
///
/// References: Dormand & Prince (1980), J. Comp. Appl. Math. 6; Hairer, Nørsett & Wanner,
/// "Solving ODEs I" (2nd ed. 1993), sec. II.4 (starting step), II.6 (dense output of DOPRI5),
/// IV.2 (step-size control); Brent (1973), "Algorithms for minimization without derivatives",
/// ch. 4.
///
/// Usage:
/// \code
///   using State = Eigen::Matrix<double, 2, 1>;
///   auto rhs = [](double, const State &y, State &dydt) { dydt << y(1), -y(0); };
///   vtank::rbd::AdaptiveOptions options;
///   options.rtol = 1e-10;
///   auto solver = vtank::rbd::make_dormand_prince<State>(rhs, options);
///   solver.reset(0.0, State(1.0, 0.0));
///   while (solver.step(10.0)) {
///     // first falling zero of y0 inside the last step, to 1e-12 s:
///     auto g = [](double, const State &y) { return y(0); };
///     if (auto t_event = vtank::rbd::locate_event(solver, g, -1, 1e-12)) { /* ... */ }
///   }
/// \endcode
/// A change of the right-hand side between steps (a discontinuous input: rudder order, wave
/// start) must be followed by reset(): both steppers reuse f(t, y) of the last step end (FSAL).
#include "vtank/core/error.hpp"
#include "vtank/rbd/event_location.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

namespace vtank::rbd {

/// Type-erased right-hand side dy/dt = f(t, y); a lambda as template argument F is faster.
template <class State>
using OdeFunction = std::function<void(double t, const State &y, State &dydt)>;

/// Settings of the adaptive stepper. Error test per component i of the embedded estimate e:
/// sqrt(mean((e_i / (atol + rtol max(|y_n,i|, |y_n+1,i|)))^2)) <= 1 (Hairer et al. II.4).
struct AdaptiveOptions {
  double rtol = 1e-8;        ///< relative tolerance
  double atol = 1e-10;       ///< absolute tolerance, in the units of the state
  double initial_step = 0.0; ///< first step [time unit]; 0 = Hairer's starting-step heuristic
  double max_step = std::numeric_limits<double>::infinity(); ///< largest step [time unit]
  double min_step = 1e-12;     ///< RunError when an accepted step would need to be smaller
  long max_steps = 50'000'000; ///< RunError when more steps (accepted + rejected) are taken
};

namespace detail {

/// Scaled RMS norm of `error` with tolerances relative to the larger of |a| and |b|.
template <class State>
double scaled_rms(const State &error, const State &a, const State &b, double rtol, double atol) {
  const auto scale = atol + rtol * a.cwiseAbs().cwiseMax(b.cwiseAbs()).array();
  return std::sqrt((error.array() / scale).square().mean());
}

} // namespace detail

/// Adaptive explicit Runge–Kutta of Dormand & Prince, 5th-order solution with 4th-order
/// embedded error estimate, first-same-as-last (6 evaluations per accepted step), PI step-size
/// control, and the 4th-order continuous extension (Hairer et al., sec. II.6, "contd5").
template <class State, class F = OdeFunction<State>> class DormandPrince54 {
public:
  DormandPrince54(F rhs, AdaptiveOptions options) : rhs_(std::move(rhs)), options_(options) {
    if (!(options_.rtol >= 0.0) || !(options_.atol >= 0.0) || options_.rtol + options_.atol <= 0.0)
      throw InputError("DormandPrince54: rtol and atol must be >= 0 and not both zero");
    if (!(options_.max_step > 0.0) || !(options_.min_step >= 0.0) || options_.initial_step < 0.0)
      throw InputError("DormandPrince54: steps must be positive");
  }

  /// (Re)starts at (t, y); forgets the step history (use after an input discontinuity).
  void reset(double t, const State &y) {
    t_ = t_previous_ = t;
    y_ = y_previous_ = y;
    for (auto &k : k_)
      k.resizeLike(y);
    stage_.resizeLike(y);
    error_.resizeLike(y);
    rhs_(t_, y_, k_[0]);
    ++n_evaluations_;
    h_ = options_.initial_step;
    h_old_error_ = 1e-4;
    have_step_ = false;
  }
  /// Restart with a given first step (> 0; e.g. next_step() before a change of coordinates).
  void reset(double t, const State &y, double initial_step) {
    reset(t, y);
    h_ = initial_step;
  }

  /// Takes one accepted step, never beyond t_limit. Returns false (doing nothing) when
  /// t() == t_limit. Throws RunError when the step collapses or max_steps is exceeded.
  bool step(double t_limit) {
    if (t_limit == t_)
      return false;
    if (t_limit < t_)
      throw std::invalid_argument("DormandPrince54::step: t_limit is before t()");
    if (h_ <= 0.0)
      h_ = initial_step(t_limit - t_);
    bool rejected_before = false;
    for (;;) {
      if (n_steps_ + n_rejected_ >= options_.max_steps)
        throw RunError("DormandPrince54: more than " + std::to_string(options_.max_steps) +
                       " steps at t = " + std::to_string(t_));
      double h = std::min(h_, options_.max_step);
      bool last = false;
      if (t_ + 1.01 * h >= t_limit) {
        h = t_limit - t_;
        last = true;
      }
      const double err = attempt(h);
      if (err <= 1.0) {
        // PI controller (Hairer et al. IV.2, beta = 0.04) with growth limits 0.2 ... 10.
        const double fac11 = std::pow(std::max(err, 1e-300), exponent_ - beta_ * 0.75);
        double factor = fac11 / std::pow(h_old_error_, beta_) / safety_;
        factor = std::clamp(factor, 1.0 / growth_max_, 1.0 / growth_min_);
        double h_new = h / factor;
        if (rejected_before)
          h_new = std::min(h_new, h);
        h_old_error_ = std::max(err, 1e-4);
        accept(last ? t_limit : t_ + h);
        h_ = last ? std::max(h_new, h_) : h_new; // a clipped last step says little about h
        return true;
      }
      ++n_rejected_;
      rejected_before = true;
      const double fac11 = std::pow(err, exponent_);
      h_ = h / std::min(1.0 / growth_min_, fac11 / safety_);
      if (std::abs(h_) < options_.min_step)
        throw RunError("DormandPrince54: step size " + std::to_string(h_) +
                       " below min_step at t = " + std::to_string(t_));
    }
  }

  [[nodiscard]] double t() const { return t_; }
  [[nodiscard]] const State &y() const { return y_; }
  [[nodiscard]] double t_previous() const { return t_previous_; }
  [[nodiscard]] const State &y_previous() const { return y_previous_; }
  /// dy/dt at (t(), y()).
  [[nodiscard]] const State &dydt() const { return k_[0]; }
  /// Step size the controller proposes next (0 before the first step with automatic start).
  [[nodiscard]] double next_step() const { return h_; }

  /// Continuous extension on [t_previous(), t()] (4th order, exact at both ends).
  [[nodiscard]] State dense(double t) const {
    if (!have_step_)
      return y_;
    const double h = t_ - t_previous_;
    const double s = (t - t_previous_) / h;
    const double s1 = 1.0 - s;
    // Hairer et al. II.6: y(t0 + s h) = y0 + s (r2 + s1 (r3 + s (r4 + s1 r5))).
    const State r2 = y_ - y_previous_;
    const State r3 = h * kp_[0] - r2;
    const State r4 = r2 - h * k_[0] - r3;
    const State r5 =
        h * (d1 * kp_[0] + d3 * kp_[2] + d4 * kp_[3] + d5 * kp_[4] + d6 * kp_[5] + d7 * k_[0]);
    return y_previous_ + s * (r2 + s1 * (r3 + s * (r4 + s1 * r5)));
  }

  [[nodiscard]] long n_steps() const { return n_steps_; }
  [[nodiscard]] long n_rejected() const { return n_rejected_; }
  [[nodiscard]] long n_evaluations() const { return n_evaluations_; }

private:
  // Tableau of Dormand & Prince (1980), RK5(4)7M.
  static constexpr double c2 = 1.0 / 5, c3 = 3.0 / 10, c4 = 4.0 / 5, c5 = 8.0 / 9;
  static constexpr double a21 = 1.0 / 5;
  static constexpr double a31 = 3.0 / 40, a32 = 9.0 / 40;
  static constexpr double a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9;
  static constexpr double a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561,
                          a54 = -212.0 / 729;
  static constexpr double a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247,
                          a64 = 49.0 / 176, a65 = -5103.0 / 18656;
  static constexpr double a71 = 35.0 / 384, a73 = 500.0 / 1113, a74 = 125.0 / 192,
                          a75 = -2187.0 / 6784, a76 = 11.0 / 84;
  static constexpr double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920,
                          e5 = -17253.0 / 339200, e6 = 22.0 / 525, e7 = -1.0 / 40;
  static constexpr double d1 = -12715105075.0 / 11282082432.0, d3 = 87487479700.0 / 32700410799.0,
                          d4 = -10690763975.0 / 1880347072.0, d5 = 701980252875.0 / 199316789632.0,
                          d6 = -1453857185.0 / 822651844.0, d7 = 69997945.0 / 29380423.0;
  static constexpr double exponent_ = 0.2, beta_ = 0.04, safety_ = 0.9;
  static constexpr double growth_min_ = 0.2, growth_max_ = 10.0;

  // Hairer et al. II.4: h from the size of y, f(y) and an estimate of the second derivative.
  double initial_step(double span) {
    const double d0 = detail::scaled_rms(y_, y_, y_, options_.rtol, options_.atol);
    const double d1n = detail::scaled_rms(k_[0], y_, y_, options_.rtol, options_.atol);
    double h0 = (d0 < 1e-10 || d1n < 1e-10) ? 1e-6 : 0.01 * d0 / d1n;
    h0 = std::min({h0, options_.max_step, span});
    stage_ = y_ + h0 * k_[0];
    rhs_(t_ + h0, stage_, k_[1]);
    ++n_evaluations_;
    error_ = (k_[1] - k_[0]) / h0;
    const double d2 = detail::scaled_rms(error_, y_, y_, options_.rtol, options_.atol);
    const double dmax = std::max(d1n, d2);
    const double h1 = dmax <= 1e-15 ? std::max(1e-6, h0 * 1e-3) : std::pow(0.01 / dmax, 0.2);
    return std::min({100.0 * h0, h1, options_.max_step, span});
  }

  // Stages of one trial step of size h from (t_, y_); returns the scaled error norm.
  double attempt(double h) {
    auto &k = k_;
    stage_ = y_ + h * (a21 * k[0]);
    rhs_(t_ + c2 * h, stage_, k[1]);
    stage_ = y_ + h * (a31 * k[0] + a32 * k[1]);
    rhs_(t_ + c3 * h, stage_, k[2]);
    stage_ = y_ + h * (a41 * k[0] + a42 * k[1] + a43 * k[2]);
    rhs_(t_ + c4 * h, stage_, k[3]);
    stage_ = y_ + h * (a51 * k[0] + a52 * k[1] + a53 * k[2] + a54 * k[3]);
    rhs_(t_ + c5 * h, stage_, k[4]);
    stage_ = y_ + h * (a61 * k[0] + a62 * k[1] + a63 * k[2] + a64 * k[3] + a65 * k[4]);
    rhs_(t_ + h, stage_, k[5]);
    y_new_ = y_ + h * (a71 * k[0] + a73 * k[2] + a74 * k[3] + a75 * k[4] + a76 * k[5]);
    rhs_(t_ + h, y_new_, k[6]);
    n_evaluations_ += 6;
    error_ = h * (e1 * k[0] + e3 * k[2] + e4 * k[3] + e5 * k[4] + e6 * k[5] + e7 * k[6]);
    return detail::scaled_rms(error_, y_, y_new_, options_.rtol, options_.atol);
  }

  void accept(double t_new) {
    t_previous_ = t_;
    y_previous_ = y_;
    t_ = t_new;
    y_ = y_new_;
    for (int i = 0; i < 6; ++i)
      kp_[i] = k_[i];
    k_[0] = k_[6]; // FSAL
    ++n_steps_;
    have_step_ = true;
  }

  F rhs_;
  AdaptiveOptions options_;
  double t_ = 0.0, t_previous_ = 0.0, h_ = 0.0, h_old_error_ = 1e-4;
  State y_, y_previous_, y_new_, stage_, error_;
  State k_[7];  // stages of the current trial; k_[0] = f(t_, y_)
  State kp_[6]; // stages of the last accepted step, for dense output
  long n_steps_ = 0, n_rejected_ = 0, n_evaluations_ = 0;
  bool have_step_ = false;
};

/// Builds a DormandPrince54 with the callable type deduced: make_dormand_prince<State>(f, opt).
template <class State, class F>
DormandPrince54<State, std::decay_t<F>> make_dormand_prince(F &&rhs, AdaptiveOptions options) {
  return DormandPrince54<State, std::decay_t<F>>(std::forward<F>(rhs), options);
}

/// Classic 4th-order Runge–Kutta with fixed user step; dense output by cubic Hermite
/// interpolation of y and f at both ends of the last step (3rd order, C1 across steps).
template <class State, class F = OdeFunction<State>> class RungeKutta4 {
public:
  explicit RungeKutta4(F rhs) : rhs_(std::move(rhs)) {}

  void reset(double t, const State &y) {
    t_ = t_previous_ = t;
    y_ = y_previous_ = y;
    for (auto &k : k_)
      k.resizeLike(y);
    stage_.resizeLike(y);
    f_.resizeLike(y);
    f_previous_.resizeLike(y);
    rhs_(t_, y_, f_);
    f_previous_ = f_;
  }

  /// Advances by h (> 0) from t(); 4 evaluations (the first is reused from the last step end).
  void step(double h) {
    if (!(h > 0.0))
      throw std::invalid_argument("RungeKutta4::step: h must be positive");
    stage_ = y_ + (0.5 * h) * f_;
    rhs_(t_ + 0.5 * h, stage_, k_[0]);
    stage_ = y_ + (0.5 * h) * k_[0];
    rhs_(t_ + 0.5 * h, stage_, k_[1]);
    stage_ = y_ + h * k_[1];
    rhs_(t_ + h, stage_, k_[2]);
    y_previous_ = y_;
    f_previous_ = f_;
    t_previous_ = t_;
    y_ += (h / 6.0) * (f_ + 2.0 * (k_[0] + k_[1]) + k_[2]);
    t_ = t_previous_ + h;
    rhs_(t_, y_, f_);
  }

  [[nodiscard]] double t() const { return t_; }
  [[nodiscard]] const State &y() const { return y_; }
  [[nodiscard]] double t_previous() const { return t_previous_; }
  [[nodiscard]] const State &y_previous() const { return y_previous_; }
  /// dy/dt at (t(), y()).
  [[nodiscard]] const State &dydt() const { return f_; }

  /// Cubic Hermite interpolant on [t_previous(), t()].
  [[nodiscard]] State dense(double t) const {
    const double h = t_ - t_previous_;
    if (h == 0.0)
      return y_;
    const double s = (t - t_previous_) / h;
    const double h00 = (1.0 + 2.0 * s) * (1.0 - s) * (1.0 - s);
    const double h10 = s * (1.0 - s) * (1.0 - s);
    const double h01 = s * s * (3.0 - 2.0 * s);
    const double h11 = s * s * (s - 1.0);
    return h00 * y_previous_ + (h10 * h) * f_previous_ + h01 * y_ + (h11 * h) * f_;
  }

private:
  F rhs_;
  double t_ = 0.0, t_previous_ = 0.0;
  State y_, y_previous_, stage_, f_, f_previous_;
  State k_[3];
};

/// Builds a RungeKutta4 with the callable type deduced: make_runge_kutta4<State>(f).
template <class State, class F> RungeKutta4<State, std::decay_t<F>> make_runge_kutta4(F &&rhs) {
  return RungeKutta4<State, std::decay_t<F>>(std::forward<F>(rhs));
}

} // namespace vtank::rbd

namespace vtank::rbd {
// The type-erased variants are compiled once in ode.cpp.
extern template class DormandPrince54<Eigen::VectorXd>;
extern template class RungeKutta4<Eigen::VectorXd>;
} // namespace vtank::rbd
