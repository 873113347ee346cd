#include "vtank/maneuver/wageningen_b.hpp"

#include "vtank/core/error.hpp"

#include <cmath>
#include <string>

namespace vtank::maneuver {
namespace {

double ipow(double x, int n) {
  double r = 1.0;
  for (int i = 0; i < n; ++i) {
    r *= x;
  }
  return r;
}

double cubic(const std::array<double, 4> &c, double J) {
  return c[0] + J * (c[1] + J * (c[2] + J * c[3]));
}

double correction(const std::array<std::array<double, 3>, 3> &c, double J, double Rn) {
  if (!(Rn > 2e6)) {
    return 0.0;
  }
  const double L = std::log10(Rn) - 0.301;
  double s = 0.0;
  for (int p = 2; p >= 0; --p) {
    const auto &cj = c[static_cast<std::size_t>(p)];
    s = s * L + (cj[0] + J * (cj[1] + J * cj[2]));
  }
  return s;
}

template <class Terms>
std::array<double, 4> collapse(const Terms &terms, const WageningenBParams &p) {
  std::array<double, 4> c{};
  for (const auto &t : terms) {
    c[static_cast<std::size_t>(t.s_J)] +=
        t.C * ipow(p.P_D, t.t_PD) * ipow(p.AE_A0, t.u_AEA0) * ipow(double(p.Z), t.v_Z);
  }
  return c;
}

template <class Terms>
std::array<std::array<double, 3>, 3> collapse_reynolds(const Terms &terms,
                                                       const WageningenBParams &p) {
  std::array<std::array<double, 3>, 3> c{};
  for (const auto &t : terms) {
    c[static_cast<std::size_t>(t.p_L)][static_cast<std::size_t>(t.j_J)] +=
        t.C * ipow(p.AE_A0, t.a_AEA0) * ipow(p.P_D, t.b_PD) * ipow(double(p.Z), t.z_Z);
  }
  return c;
}

} // namespace

WageningenB::WageningenB(const WageningenBParams &params) : p_(params) {
  if (p_.Z < 2 || p_.Z > 7 || p_.AE_A0 < 0.3 || p_.AE_A0 > 1.05 || p_.P_D < 0.5 || p_.P_D > 1.4) {
    throw InputError("Wageningen B-series valid for 2 <= Z <= 7, 0.3 <= AE_A0 <= 1.05, "
                     "0.5 <= P_D <= 1.4; got Z = " +
                     std::to_string(p_.Z) + ", AE_A0 = " + std::to_string(p_.AE_A0) +
                     ", P_D = " + std::to_string(p_.P_D));
  }
  kt_ = collapse(bseries::kt_terms, p_);
  kq_ = collapse(bseries::kq_terms, p_);
  if (p_.reynolds_correction) {
    dkt_ = collapse_reynolds(bseries::dkt_terms, p_);
    dkq_ = collapse_reynolds(bseries::dkq_terms, p_);
  }
}

double WageningenB::kt(double J, double Rn) const {
  return cubic(kt_, J) + correction(dkt_, J, Rn);
}

double WageningenB::kq(double J, double Rn) const {
  return cubic(kq_, J) + correction(dkq_, J, Rn);
}

} // namespace vtank::maneuver
