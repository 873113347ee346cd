#pragma once
/// Propeller thrust in maneuvering with the MMG wake model (Yasukawa & Yoshimura 2015, eqs. 10-13).
///
/// ```toml
/// [[ship.propellers]]
/// D = 0.216            # m
/// t_P = 0.22
/// w_P0 = 0.40
/// x_P = -0.48          # x'_P (by L)
/// C1 = 2.0
/// C2_pos = 1.6         # C_2 for β_P > 0
/// C2_neg = 1.1         # C_2 for β_P < 0
/// y = 0.0              # m, lateral position (twin screws: ±)
/// [ship.propellers.open_water]
/// type = "polynomial"
/// k = [0.2931, -0.2753, -0.1385]
/// ```
#include "vtank/maneuver/open_water.hpp"

#include <memory>

namespace vtank::maneuver {

/// Geometry, interaction coefficients and open-water model of one propeller.
struct PropellerParams {
  double D = 0.0;      ///< diameter, m
  double t_P = 0.0;    ///< thrust deduction factor (constant in maneuvering)
  double w_P0 = 0.0;   ///< wake fraction at the propeller in straight motion
  double x_P = -0.48;  ///< x'_P: longitudinal position by L (β_P = β − x'_P r')
  double C1 = 2.0;     ///< wake change coefficient C_1
  double C2_pos = 1.6; ///< C_2 for β_P > 0
  double C2_neg = 1.1; ///< C_2 for β_P < 0
  double y = 0.0;      ///< lateral position, m (starboard positive); thrust moment −y·X_P
  std::shared_ptr<const OpenWaterModel> open_water;
};

/// Operating point of one propeller at one instant.
struct PropellerPoint {
  double n = 0.0;      ///< revolutions, rev/s
  double u_P = 0.0;    ///< axial inflow u(1 − w_P), m/s
  double KT = 0.0;     ///< T/(ρn²D⁴) (0 when n = 0)
  double J = 0.0;      ///< u_P/(nD) (0 when n = 0)
  double thrust = 0.0; ///< T, N
};

/// Propeller thrust with the MMG wake model
/// (1 − w_P)/(1 − w_P0) = 1 + [1 − exp(−C₁|β_P|)](C₂ − 1), β_P = β − x'_P r'.
/// Astern revolutions (n < 0) need a four-quadrant open-water model (RunError otherwise).
class Propeller {
public:
  /// InputError for D ≤ 0, a missing open-water model or factors outside [0, 1).
  explicit Propeller(PropellerParams params);
  /// Operating point at surge u (m/s), drift β (rad), r' and n (rev/s); rho, nu of the water.
  [[nodiscard]] PropellerPoint evaluate(double u, double beta, double r_prime, double n, double rho,
                                        double nu) const;
  [[nodiscard]] const PropellerParams &params() const { return p_; }

private:
  PropellerParams p_;
};

} // namespace vtank::maneuver
