#pragma once
/// Principal particulars, mass properties and added masses of a ship (SI, MMG axes: origin at
/// midship on the waterline, x forward, y starboard, z down). Yasukawa & Yoshimura (2015), sec. 2.
#include <optional>
#include <string>

namespace vtank::maneuver {

/// Particulars and inertia of one ship at one scale. Non-dimensional added masses follow the MMG
/// convention: m'_x, m'_y by ½ρL²d, J'_z by ½ρL⁴d (Yasukawa & Yoshimura 2015, eq. 4).
struct Particulars {
  std::string name;          ///< e.g. "KVLCC2 L7 model"
  std::string citation;      ///< literature source of the data (required in ship files)
  double L = 0.0;            ///< length between perpendiculars L_pp, m
  double B = 0.0;            ///< breadth, m
  double d = 0.0;            ///< draught (even keel), m
  double displacement = 0.0; ///< displaced volume ∇, m³
  double x_G = 0.0;          ///< centre of gravity ahead of midship, m
  double rho = 1025.0;       ///< water density, kg/m³
  double nu = 1.188e-6;   ///< kinematic viscosity, m²/s (ITTC fresh 15 °C 1.139e-6, sea 1.188e-6)
  double k_zz = 0.25;     ///< yaw radius of gyration about G divided by L (I_zG = m (k_zz L)²)
  double m_x_prime = 0.0; ///< surge added mass m'_x
  double m_y_prime = 0.0; ///< sway added mass m'_y
  double J_z_prime = 0.0; ///< yaw added moment of inertia J'_z
  std::optional<double> wetted_surface; ///< wetted surface S, m² (needed for friction scaling)
  double scale = 1.0; ///< geometric scale ratio λ of this definition (1 = full scale)

  /// Optional roll (4-DOF) data; roll is simulated only when `roll` is set.
  struct Roll {
    double GM = 0.0;             ///< transverse metacentric height, m
    double z_G = 0.0;            ///< height of G above the waterline, m (z_G positive up here)
    double k_xx = 0.0;           ///< roll radius of gyration about G divided by B
    double J_x_prime = 0.0;      ///< roll added inertia by ½ρL⁴d
    double damping_ratio = 0.05; ///< linear roll damping as a fraction of critical damping
  };
  std::optional<Roll> roll;

  /// Mass m = ρ∇, kg.
  [[nodiscard]] double mass() const { return rho * displacement; }
  /// ½ρL²d, kg: the MMG mass scale.
  [[nodiscard]] double mass_scale() const { return 0.5 * rho * L * L * d; }
  /// Yaw moment of inertia about G, kg m².
  [[nodiscard]] double I_zG() const { return mass() * (k_zz * L) * (k_zz * L); }
  /// Validates the values (InputError naming the first bad field).
  void validate() const;
};

} // namespace vtank::maneuver
