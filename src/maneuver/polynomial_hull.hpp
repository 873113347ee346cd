#pragma once
/// General polynomial ("Abkowitz/derivative") hull model, as produced by captive tests:
/// each of X', Y', N', K' is a sum of terms C · u'^a v'^b r'^c φ^e (optionally |·| factors).
///
/// ```toml
/// [ship.hull]
/// type = "polynomial"
/// speed_reference = "U"        # "U": u' = u/U, forces by ½ρLdU²; "U0": by the approach speed
/// u_variable = "u"             # "u": u' = u/U_ref; "du": u' = (u − U0)/U_ref
/// [[ship.hull.X]]
/// coefficient = -0.022         # −R'_0
/// [[ship.hull.Y]]
/// coefficient = -0.315
/// v = 1
/// [[ship.hull.Y]]
/// coefficient = -1.607
/// v = 2
/// r = 0
/// abs = "v"                    # Y'_v|v| v'|v'|
/// ```
#include "vtank/maneuver/hull_model.hpp"

#include <string>
#include <vector>

namespace vtank::maneuver {

/// One polynomial term C · u'^a · v'^b · r'^c · φ^e; a variable listed in `abs` enters one of its
/// powers as |x| (e.g. v'|v'| is b = 2 with abs v).
struct PolynomialTerm {
  double coefficient = 0.0;
  int u = 0, v = 0, r = 0, phi = 0;
  bool abs_u = false, abs_v = false, abs_r = false, abs_phi = false;
};

/// Parameters of the polynomial hull. Non-dimensionalisation: forces by ½ρ L d U_ref², moments by
/// ½ρ L² d U_ref² (MMG "Lpp·d" convention), v' = v/U_ref, r' = r L/U_ref, φ in rad.
struct PolynomialHullParams {
  enum class SpeedReference { instantaneous, approach }; ///< U_ref = U or U0
  enum class SurgeVariable { ratio, perturbation };      ///< u' = u/U_ref or (u − U0)/U_ref
  SpeedReference speed_reference = SpeedReference::instantaneous;
  SurgeVariable u_variable = SurgeVariable::ratio;
  std::vector<PolynomialTerm> X, Y, N, K;
};

/// Polynomial hull model; evaluation cost is one pow-free product per term.
class PolynomialHull final : public HullModel {
public:
  /// InputError when a term has a negative exponent or > 8.
  explicit PolynomialHull(PolynomialHullParams params);
  [[nodiscard]] Loads loads(const Motion &motion, const Particulars &ship,
                            double U0) const override;
  [[nodiscard]] bool is_port_starboard_symmetric() const override;

private:
  PolynomialHullParams p_;
};

} // namespace vtank::maneuver
