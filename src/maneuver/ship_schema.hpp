#pragma once
/// The ship definition as data (TOML `[ship]` table): declared schema and conversion to Ship.
/// See data/ships/kvlcc2_l7.toml for a complete example.
#include "vtank/core/config/schema.hpp"
#include "vtank/maneuver/ship.hpp"

namespace vtank::maneuver {

/// The parsed `[ship]` table (user units converted to SI by the schema); flat like the file.
struct ShipDefinition {
  std::string name, citation;
  double scale = 1.0;
  double L = 0.0, B = 0.0, d = 0.0, displacement = 0.0, x_G = 0.0, rho = 1025.0, nu = 1.188e-6;
  double k_zz = 0.25, m_x = 0.0, m_y = 0.0, J_z = 0.0;
  std::optional<double> wetted_surface;
  double approach_speed = 0.0;
  struct RollInput {
    bool enabled = false;
    double GM = 0.0, z_G = 0.0, k_xx = 0.0, J_x_prime = 0.0, damping_ratio = 0.05;
  } roll;
  std::shared_ptr<HullModel> hull;
  struct PropellerInput {
    double D = 0.0, t_P = 0.0, w_P0 = 0.0, x_P = -0.48, C1 = 2.0, C2_pos = 1.6, C2_neg = 1.1;
    double y = 0.0;
    std::shared_ptr<OpenWaterModel> open_water;
  };
  std::vector<PropellerInput> propellers;
  std::vector<std::shared_ptr<MmgRudder>> rudders;
  SteeringGear steering;
  struct EngineInput {
    std::string mode = "self_propulsion";
    double rpm = 0.0;  ///< rev/s
    double rate = 0.0; ///< rev/s², 0 = instantaneous
  } engine;
};

/// Schema of the `[ship]` table.
const config::Schema<ShipDefinition> &ship_schema();
/// Builds and validates the Ship (InputError on inconsistent data).
Ship build_ship(const ShipDefinition &definition);

/// Froude scaling of a ship definition to scale ratio λ_new (geometric: lengths ∝ λ, speeds
/// ∝ √λ, rpm and rates ∝ 1/√λ, times ∝ √λ) into water of density rho and viscosity nu. The
/// non-dimensional hull coefficients are kept except R′_0, which gets the ITTC-1957 friction
/// correction ΔR′_0 = (C_F(Re_new) − C_F(Re_old)) S/(L d), C_F = 0.075/(log10 Re − 2)²,
/// Re = U0 L/ν (needs the wetted surface; MMG hull only). Wake fractions are not scaled.
Ship froude_scale(const Ship &ship, double new_scale, double rho, double nu);

/// ITTC-1957 model-ship correlation line C_F = 0.075/(log10 Re − 2)².
double ittc57_friction(double Re);

} // namespace vtank::maneuver
