#pragma once
/// Wageningen B-series open-water polynomials K_T, K_Q(J; Z, P/D, A_E/A_0) with the Reynolds
/// correction (Oosterveld & van Oossanen 1975; Bernitsas, Ray & Kinley 1981).
///
/// ```toml
/// [[ship.propellers]]
/// [ship.propellers.open_water]
/// type = "wageningen_b"
/// Z = 4
/// P_D = 1.0
/// AE_A0 = 0.55
/// reynolds_correction = true
/// ```
#include "vtank/maneuver/open_water.hpp"

#include <array>

namespace vtank::maneuver {

namespace bseries {
/// K = C · J^s (P/D)^t (A_E/A_0)^u Z^v.
struct Term {
  double C;
  int s_J, t_PD, u_AEA0, v_Z;
};
/// ΔK = C · L^p (A_E/A_0)^a (P/D)^b Z^z J^j, L = log10(Rn) − 0.301.
struct ReynoldsTerm {
  double C;
  int p_L, a_AEA0, b_PD, z_Z, j_J;
};
extern const std::array<Term, 39> kt_terms;
extern const std::array<Term, 47> kq_terms;
extern const std::array<ReynoldsTerm, 9> dkt_terms;
extern const std::array<ReynoldsTerm, 13> dkq_terms;
} // namespace bseries

/// Parameters of a B-series propeller (validity 2 ≤ Z ≤ 7, 0.3 ≤ A_E/A_0 ≤ 1.05, 0.5 ≤ P/D ≤ 1.4).
struct WageningenBParams {
  int Z = 4;
  double P_D = 1.0;
  double AE_A0 = 0.55;
  bool reynolds_correction = true; ///< applied for Rn > 2e6 only (the series' own Rn is 2e6)
};

/// B-series K_T, K_Q: the 39/47-term polynomials are collapsed to cubics in J on construction.
class WageningenB final : public OpenWaterModel {
public:
  /// InputError outside the series' validity range.
  explicit WageningenB(const WageningenBParams &params);
  [[nodiscard]] double kt(double J, double Rn) const override;
  /// Torque coefficient K_Q = Q/(ρn²D⁵).
  [[nodiscard]] double kq(double J, double Rn) const;
  /// c_0.75R / D = 2.073 (A_E/A_0)/Z (B-series blade outline, Bernitsas et al. 1981).
  [[nodiscard]] double chord_075_over_D() const override { return 2.073 * p_.AE_A0 / p_.Z; }
  [[nodiscard]] std::string type() const override { return "wageningen_b"; }

private:
  WageningenBParams p_;
  std::array<double, 4> kt_{}, kq_{};                  // coefficients of J^0..J^3 at Rn = 2e6
  std::array<std::array<double, 3>, 3> dkt_{}, dkq_{}; // [power of L][power of J]
};

} // namespace vtank::maneuver
