#pragma once
/// Event location on the dense output of a stepper (part of contract A, included by ode.hpp):
/// Brent's method (Brent 1973, "Algorithms for minimization without derivatives", ch. 4).
/// A Stepper provides t(), t_previous(), y(), y_previous() and dense(t).
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

namespace vtank::rbd {

namespace detail {

/// Brent's root finder (inverse quadratic interpolation, secant, bisection) on [a, b] with
/// fa, fb of opposite sign (or one zero); returns a point within tol of a root of f.
template <class G> double brent_root(G &&f, double a, double b, double fa, double fb, double tol) {
  if (fa == 0.0)
    return a;
  if (fb == 0.0)
    return b;
  double c = a, fc = fa, d = b - a, e = d;
  for (int iteration = 0; iteration < 200; ++iteration) {
    if ((fb > 0.0) == (fc > 0.0)) { // keep the root between b and c
      c = a;
      fc = fa;
      d = e = b - a;
    }
    if (std::abs(fc) < std::abs(fb)) { // b is the best estimate
      a = b;
      b = c;
      c = a;
      fa = fb;
      fb = fc;
      fc = fa;
    }
    const double tol1 = 2.0 * std::numeric_limits<double>::epsilon() * std::abs(b) + 0.5 * tol;
    const double m = 0.5 * (c - b);
    if (std::abs(m) <= tol1 || fb == 0.0)
      return b;
    if (std::abs(e) >= tol1 && std::abs(fa) > std::abs(fb)) {
      double p, q;
      const double s = fb / fa;
      if (a == c) { // secant
        p = 2.0 * m * s;
        q = 1.0 - s;
      } else { // inverse quadratic interpolation
        const double qa = fa / fc, r = fb / fc;
        p = s * (2.0 * m * qa * (qa - r) - (b - a) * (r - 1.0));
        q = (qa - 1.0) * (r - 1.0) * (s - 1.0);
      }
      if (p > 0.0)
        q = -q;
      else
        p = -p;
      if (2.0 * p < std::min(3.0 * m * q - std::abs(tol1 * q), std::abs(e * q))) {
        e = d;
        d = p / q;
      } else {
        d = m;
        e = m;
      }
    } else {
      d = m;
      e = m;
    }
    a = b;
    fa = fb;
    b += std::abs(d) > tol1 ? d : (m > 0.0 ? tol1 : -tol1);
    fb = f(b);
  }
  return b;
}

inline bool crosses(double g0, double g1, int direction) {
  const bool rising = g0 < 0.0 && g1 >= 0.0;
  const bool falling = g0 > 0.0 && g1 <= 0.0;
  return direction > 0 ? rising : direction < 0 ? falling : (rising || falling);
}

} // namespace detail

/// First root of g(t, y(t)) in (t_previous(), t()] of the stepper's last step, found on its
/// dense output: direction +1 = rising only, -1 = falling only, 0 = either. The step is scanned
/// in 4 sub-intervals so that the first of several crossings inside one step is the one found
/// (crossings closer together than a quarter step may be missed). Returns the crossing time to
/// |dt| <= tol_t, or std::nullopt if there is no sign change of the requested direction.
/// A root exactly at t_previous() belongs to the previous step and is not reported again.
template <class Stepper, class G>
std::optional<double> locate_event(const Stepper &stepper, G g, int direction, double tol_t) {
  const double t0 = stepper.t_previous(), t1 = stepper.t();
  if (!(t1 > t0))
    return std::nullopt;
  if (!(tol_t > 0.0))
    throw std::invalid_argument("locate_event: tol_t must be positive");
  auto g_at = [&](double t) { return static_cast<double>(g(t, stepper.dense(t))); };
  constexpr int n_sub = 4;
  double ta = t0;
  double ga = static_cast<double>(g(t0, stepper.y_previous()));
  for (int i = 1; i <= n_sub; ++i) {
    const double tb = i == n_sub ? t1 : t0 + (t1 - t0) * i / n_sub;
    const double gb = i == n_sub ? static_cast<double>(g(t1, stepper.y())) : g_at(tb);
    if (detail::crosses(ga, gb, direction))
      return detail::brent_root(g_at, ta, tb, ga, gb, tol_t);
    ta = tb;
    ga = gb;
  }
  return std::nullopt;
}

} // namespace vtank::rbd
