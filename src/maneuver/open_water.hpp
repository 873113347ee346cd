#pragma once
/// Propeller open-water thrust models K_T(J) (first quadrant), optionally four-quadrant C_T*(β).
///
/// ```toml
/// [[ship.propellers]]
/// [ship.propellers.open_water]
/// type = "polynomial"          # or "table", "wageningen_b"
/// k = [0.2931, -0.2753, -0.1385]
/// ```
#include <memory>
#include <string>
#include <vector>

namespace vtank::maneuver {

/// Open-water characteristics of one propeller.
class OpenWaterModel {
public:
  virtual ~OpenWaterModel() = default;
  /// Thrust coefficient K_T = T/(ρn²D⁴) at advance ratio J = V_A/(nD), n > 0; Rn is the chord
  /// Reynolds number at 0.7R/0.75R (models without a Reynolds correction ignore it).
  [[nodiscard]] virtual double kt(double J, double Rn) const = 0;
  /// Whether ct_star() is defined for all four quadrants (astern rpm, astern speed).
  [[nodiscard]] virtual bool has_four_quadrant() const { return false; }
  /// Four-quadrant thrust coefficient C_T* = T / (½ρ (V_A² + (0.7πnD)²) πD²/4) at the hydrodynamic
  /// pitch angle β = atan2(V_A, 0.7πnD) in rad (−π, π]. RunError unless has_four_quadrant().
  [[nodiscard]] virtual double ct_star(double beta) const;
  /// Chord length at 0.75R divided by D, for the Reynolds number (0 = not needed).
  [[nodiscard]] virtual double chord_075_over_D() const { return 0.0; }
  [[nodiscard]] virtual std::string type() const = 0;
};

/// K_T = Σ k_i J^i (MMG practice: k0 + k1 J + k2 J², Yasukawa & Yoshimura 2015, eq. 11).
class PolynomialKt final : public OpenWaterModel {
public:
  explicit PolynomialKt(std::vector<double> k);
  [[nodiscard]] double kt(double J, double Rn) const override;
  [[nodiscard]] std::string type() const override { return "polynomial"; }

private:
  std::vector<double> k_;
};

/// K_T(J) by linear interpolation of a table (linear extrapolation beyond the ends), with an
/// optional four-quadrant table C_T*(β) (β in rad, ascending, covering −π..π), interpolated
/// linearly — the usual representation of four-quadrant open-water tests (e.g. van Lammeren 1969).
class TableKt final : public OpenWaterModel {
public:
  /// InputError when J is not strictly increasing, sizes differ, or fewer than 2 points.
  TableKt(std::vector<double> J, std::vector<double> KT, std::vector<double> beta = {},
          std::vector<double> CT_star = {});
  [[nodiscard]] double kt(double J, double Rn) const override;
  [[nodiscard]] bool has_four_quadrant() const override { return !beta_.empty(); }
  [[nodiscard]] double ct_star(double beta) const override;
  [[nodiscard]] std::string type() const override { return "table"; }

private:
  std::vector<double> J_, KT_, beta_, CT_;
};

/// Linear interpolation in a strictly increasing table, linear extrapolation outside.
double interpolate(const std::vector<double> &x, const std::vector<double> &y, double xi);

} // namespace vtank::maneuver
