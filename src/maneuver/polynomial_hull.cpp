#include "vtank/maneuver/polynomial_hull.hpp"

#include "vtank/core/error.hpp"

#include <cmath>
#include <string>

namespace vtank::maneuver {
namespace {

double power(double x, int n, bool use_abs) {
  double result = 1.0;
  for (int i = 0; i < n; ++i) {
    result *= (use_abs && i == 0) ? std::abs(x) : x;
  }
  return result;
}

double sum(const std::vector<PolynomialTerm> &terms, double u, double v, double r, double phi) {
  double s = 0.0;
  for (const auto &t : terms) {
    s += t.coefficient * power(u, t.u, t.abs_u) * power(v, t.v, t.abs_v) * power(r, t.r, t.abs_r) *
         power(phi, t.phi, t.abs_phi);
  }
  return s;
}

// Parity of a term under the mirror (v, r, φ) -> −(v, r, φ): +1 even, −1 odd. An |x| factor is
// even in x, the remaining n − 1 powers are not.
int parity(const PolynomialTerm &t) {
  const auto odd_count = [](int n, bool a) { return a ? n - 1 : n; };
  const int n = odd_count(t.v, t.abs_v) + odd_count(t.r, t.abs_r) + odd_count(t.phi, t.abs_phi);
  return n % 2 == 0 ? 1 : -1;
}

} // namespace

PolynomialHull::PolynomialHull(PolynomialHullParams params) : p_(std::move(params)) {
  for (const auto *list : {&p_.X, &p_.Y, &p_.N, &p_.K}) {
    for (const auto &t : *list) {
      for (int e : {t.u, t.v, t.r, t.phi}) {
        if (e < 0 || e > 8) {
          throw InputError("polynomial hull term exponent " + std::to_string(e) + " outside 0..8");
        }
      }
    }
  }
}

Loads PolynomialHull::loads(const Motion &m, const Particulars &ship, double U0) const {
  using Ref = PolynomialHullParams::SpeedReference;
  const double U = p_.speed_reference == Ref::approach ? U0 : std::hypot(m.u, m.v);
  if (U <= 0.0) {
    return {};
  }
  const double u =
      p_.u_variable == PolynomialHullParams::SurgeVariable::ratio ? m.u / U : (m.u - U0) / U;
  const double v = m.v / U, r = m.r * ship.L / U;
  const double q = 0.5 * ship.rho * ship.L * ship.d * U * U;
  return {q * sum(p_.X, u, v, r, m.phi), q * sum(p_.Y, u, v, r, m.phi),
          q * ship.L * sum(p_.N, u, v, r, m.phi), q * ship.L * sum(p_.K, u, v, r, m.phi)};
}

bool PolynomialHull::is_port_starboard_symmetric() const {
  for (const auto &t : p_.X) {
    if (parity(t) != 1) {
      return false;
    }
  }
  for (const auto *list : {&p_.Y, &p_.N, &p_.K}) {
    for (const auto &t : *list) {
      if (parity(t) != -1) {
        return false;
      }
    }
  }
  return true;
}

} // namespace vtank::maneuver
