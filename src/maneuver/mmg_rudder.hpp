#pragma once
/// MMG rudder force model (Yasukawa & Yoshimura 2015, eqs. 14-23), one entry per rudder.
///
/// ```toml
/// [[ship.rudders]]
/// type = "mmg"
/// A_R = 0.0539         # m²
/// H_R = 0.345          # m
/// f_alpha = 2.747      # omit for Fujii's formula 6.13Λ/(Λ + 2.25), Λ = H_R²/A_R
/// t_R = 0.387
/// a_H = 0.312
/// x_H = -0.464         # x'_H (by L)
/// x_R = -0.5           # x'_R (by L)
/// gamma_R_neg = 0.395  # γ_R for β_R < 0
/// gamma_R_pos = 0.640  # γ_R for β_R > 0
/// l_R = -0.710         # ℓ'_R
/// epsilon = 1.09
/// kappa = 0.50
/// propeller = 0        # index of the propeller in front of it
/// ```
#include "vtank/maneuver/hull_model.hpp"
#include "vtank/maneuver/propeller.hpp"

#include <optional>

namespace vtank::maneuver {

/// Parameters of one MMG rudder.
struct MmgRudderParams {
  double A_R = 0.0;              ///< rudder area (movable part), m²
  double H_R = 0.0;              ///< rudder span, m
  std::optional<double> f_alpha; ///< normal-force gradient, 1/rad; Fujii's formula if absent
  double t_R = 0.0;              ///< steering resistance deduction factor
  double a_H = 0.0;              ///< rudder force increase factor
  double x_H = 0.0;              ///< x'_H: position of the additional lateral force, by L
  double x_R = -0.5;             ///< x'_R: rudder position, by L
  double gamma_R_neg = 0.0;      ///< flow-straightening coefficient for β_R < 0
  double gamma_R_pos = 0.0;      ///< flow-straightening coefficient for β_R > 0
  double l_R = 0.0;              ///< ℓ'_R: effective longitudinal position, by L
  double epsilon = 1.0;          ///< ε = (1 − w_R)/(1 − w_P)
  double kappa = 0.5;            ///< κ: propeller slipstream factor
  double y = 0.0;                ///< lateral position, m (twin rudders ±)
  double z = 0.0;                ///< depth of the centre of effort below the waterline, m (roll)
  int propeller = 0;             ///< index of the propeller ahead of this rudder
};

/// Rudder inflow and forces at one instant.
struct RudderPoint {
  double u_R = 0.0, v_R = 0.0, alpha_R = 0.0, F_N = 0.0;
  Loads loads;
};

/// MMG rudder: F_N = ½ρA_R U_R² f_α sin α_R, α_R = δ − atan(v_R/u_R), v_R = Uγ_Rβ_R,
/// β_R = β − ℓ'_R r', u_R = εu_P √(η[1 + κ(√(1 + 8K_T/(πJ²)) − 1)]² + 1 − η), η = D/H_R;
/// X_R = −(1 − t_R)F_N sin δ, Y_R = −(1 + a_H)F_N cos δ, N_R = −(x_R + a_H x_H)F_N cos δ.
class MmgRudder {
public:
  explicit MmgRudder(MmgRudderParams params);
  /// Fujii's f_α = 6.13Λ/(Λ + 2.25) with Λ = H_R²/A_R (Fujii & Tsuda 1961).
  [[nodiscard]] static double fujii_f_alpha(double A_R, double H_R);
  /// Forces at rudder angle δ (rad) for ship speed U (m/s), drift β (rad), r' and the
  /// operating point of the propeller ahead of it (diameter D).
  [[nodiscard]] RudderPoint evaluate(double delta, double U, double beta, double r_prime,
                                     const PropellerPoint &prop, double D,
                                     const Particulars &ship) const;
  [[nodiscard]] const MmgRudderParams &params() const { return p_; }
  [[nodiscard]] double f_alpha() const { return f_alpha_; }

private:
  MmgRudderParams p_;
  double f_alpha_;
};

} // namespace vtank::maneuver
