#pragma once
/// MMG 3-DOF hull force model (Yasukawa & Yoshimura 2015, eqs. 7-9).
///
/// ```toml
/// [ship.hull]
/// type = "mmg"
/// R0 = 0.022
/// X_vv = -0.040
/// X_vr = 0.002
/// X_rr = 0.011
/// X_vvvv = 0.771
/// Y_v = -0.315
/// Y_r = 0.083
/// Y_vvv = -1.607
/// Y_vvr = 0.379
/// Y_vrr = -0.391
/// Y_rrr = 0.008
/// N_v = -0.137
/// N_r = -0.049
/// N_vvv = -0.030
/// N_vvr = -0.294
/// N_vrr = 0.055
/// N_rrr = -0.013
/// ```
#include "vtank/maneuver/hull_model.hpp"

namespace vtank::maneuver {

/// Non-dimensional MMG hull derivatives (forces by ½ρLdU², moments by ½ρL²dU²,
/// v' = v_m/U, r' = rL/U). R0 is the straight-ahead resistance coefficient R'_0.
struct MmgHullParams {
  double R0 = 0.0;
  double X_vv = 0.0, X_vr = 0.0, X_rr = 0.0, X_vvvv = 0.0;
  double Y_v = 0.0, Y_r = 0.0, Y_vvv = 0.0, Y_vvr = 0.0, Y_vrr = 0.0, Y_rrr = 0.0;
  double N_v = 0.0, N_r = 0.0, N_vvv = 0.0, N_vvr = 0.0, N_vrr = 0.0, N_rrr = 0.0;
};

/// X'_H = −R'_0 + X'_vv v'² + X'_vr v'r' + X'_rr r'² + X'_vvvv v'⁴,
/// Y'_H = Y'_v v' + Y'_r r' + Y'_vvv v'³ + Y'_vvr v'²r' + Y'_vrr v'r'² + Y'_rrr r'³, N'_H likewise.
class MmgHull final : public HullModel {
public:
  explicit MmgHull(const MmgHullParams &params) : p_(params) {}
  [[nodiscard]] Loads loads(const Motion &motion, const Particulars &ship,
                            double U0) const override;
  [[nodiscard]] bool is_port_starboard_symmetric() const override { return true; }
  [[nodiscard]] const MmgHullParams &params() const { return p_; }
  /// Adds ΔR'_0 (e.g. a friction correction when scaling).
  void add_resistance(double delta_R0) { p_.R0 += delta_R0; }

private:
  MmgHullParams p_;
};

} // namespace vtank::maneuver
