#pragma once
/// Equations of motion of the MMG model, 3-DOF (surge, sway, yaw) or 4-DOF with roll, about the
/// midship point (Yasukawa & Yoshimura 2015, eq. 5):
///   (m + m_x) u̇ − (m + m_y) v_m r − x_G m r² = X_H + X_R + X_P
///   (m + m_y) v̇_m + (m + m_x) u r + x_G m ṙ = Y_H + Y_R
///   (I_zG + x_G² m + J_z) ṙ + x_G m (v̇_m + u r) = N_H + N_R
/// Roll (optional): (I_x + J_x) ṗ − m z_g (v̇ + u r) = K_H + K_R − ρg∇ GM φ − damping, with the
/// matching −m z_g ṗ coupling in sway (z_g = −z_G, positive down).
#include "vtank/maneuver/ship.hpp"

#include <Eigen/Core>

namespace vtank::maneuver {

/// State: earth position x (north), y (east) of midship, heading ψ (clockwise), body u, v_m, r,
/// roll angle φ and rate p, and the distance s travelled along the track. SI, rad.
using State = Eigen::Matrix<double, 9, 1>;
enum StateIndex : int { ix = 0, iy, ipsi, iu, iv, ir, iphi, ip, is };

/// Load breakdown at one instant (body axes, midship), for output.
struct LoadBreakdown {
  Loads hull, rudder, propeller;
  double thrust = 0.0; ///< total thrust T (all propellers), N
  double U = 0.0, beta = 0.0;
};

/// The ship's right-hand side dy/dt = f(y; δ, n).
class ShipModel {
public:
  explicit ShipModel(Ship ship);
  /// dy/dt at state y, rudder angle δ (rad, all rudders), revolutions n (rev/s, all
  /// propellers), approach speed U0 (for hull models that use it); optionally the loads.
  void derivative(const State &y, double delta, double n, double U0, State &dydt,
                  LoadBreakdown *loads = nullptr) const;
  /// Total surge force X_H + X_R + X_P (N) in straight motion at speed U, δ = 0, revolutions n.
  [[nodiscard]] double straight_surge_force(double U, double n) const;
  /// Self-propulsion revolutions: n > 0 with X = 0 in straight motion at speed U (rev/s).
  /// RunError when thrust cannot balance resistance below 1000 rev/s.
  [[nodiscard]] double self_propulsion_rpm(double U) const;
  [[nodiscard]] const Ship &ship() const { return ship_; }
  [[nodiscard]] bool has_roll() const { return ship_.particulars.roll.has_value(); }

private:
  Ship ship_;
  Eigen::Matrix4d inverse_mass_; // rows/cols: u, v, r, p
  double m_ = 0, mx_ = 0, my_ = 0, zg_ = 0, restoring_ = 0, roll_damping_ = 0;
};

} // namespace vtank::maneuver
