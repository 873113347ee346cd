#pragma once
/// Analytic loads: gravity, buoyancy of a constant displaced volume, linear hydrostatic
/// restoring about an equilibrium, linear damping, and a user function.
#include "vtank/core/units.hpp"
#include "vtank/rbd/load.hpp"

#include <functional>

namespace vtank::rbd {

/// Weight m g along -Z (earth) through the centre of gravity (body point relative to O).
/// Jacobian analytic.
class Gravity final : public Load {
public:
  Gravity(double mass, const Vec3 &cg, double g = units::g0);
  [[nodiscard]] Wrench wrench(double t, const BodyState &state) const override;
  [[nodiscard]] std::string name() const override { return "gravity"; }
  [[nodiscard]] std::optional<LoadJacobian> jacobian(double t,
                                                     const BodyState &state) const override;
  void accumulate(double t, const BodyState &state, Vec6 &tau) const override;
  [[nodiscard]] bool constant_vertical_force(double &f, Vec3 &point) const override {
    f = -weight_;
    point = cg_;
    return true;
  }

private:
  double weight_;
  Vec3 cg_;
};

/// Buoyancy rho g V along +Z through the centre of buoyancy (body point relative to O); for
/// deeply submerged bodies, whose displaced volume does not change with the motion. Jacobian
/// analytic.
class Buoyancy final : public Load {
public:
  Buoyancy(double volume, const Vec3 &centre, double density = 1000.0, double g = units::g0);
  [[nodiscard]] Wrench wrench(double t, const BodyState &state) const override;
  [[nodiscard]] std::string name() const override { return "buoyancy"; }
  [[nodiscard]] std::optional<LoadJacobian> jacobian(double t,
                                                     const BodyState &state) const override;
  void accumulate(double t, const BodyState &state, Vec6 &tau) const override;
  [[nodiscard]] bool constant_vertical_force(double &f, Vec3 &point) const override {
    f = force_;
    point = centre_;
    return true;
  }

private:
  double force_;
  Vec3 centre_;
};

/// Linear hydrostatic restoring of a floating body about its equilibrium (small motions):
/// (F_Z, M_roll, M_pitch) = -C (z - z_eq, phi, theta), with C symmetric 3x3 holding C33, C35,
/// C44, C55 [N/m, N, N m/rad] (e.g. C33 = rho g A_wp, C44 = rho g V GM_T). Force along earth Z;
/// moments about the body x and y axes through O; phi, theta are the Euler angles. Use with
/// gravity and an equal constant buoyancy through the CG, or alone for the perturbation.
class HydrostaticRestoring final : public Load {
public:
  HydrostaticRestoring(const Mat3 &stiffness, double z_equilibrium);
  [[nodiscard]] Wrench wrench(double t, const BodyState &state) const override;
  [[nodiscard]] std::string name() const override { return "hydrostatic_restoring"; }

private:
  Mat3 c_;
  double z_eq_;
};

/// Linear damping tau = -D nu (body axes at O, D 6x6 [N s/m ...]). Jacobian analytic.
class LinearDamping final : public Load {
public:
  explicit LinearDamping(const Mat6 &damping);
  [[nodiscard]] Wrench wrench(double t, const BodyState &state) const override;
  [[nodiscard]] std::optional<LoadJacobian> jacobian(double t,
                                                     const BodyState &state) const override;
  [[nodiscard]] std::string name() const override { return "linear_damping"; }
  void accumulate(double t, const BodyState &state, Vec6 &tau) const override;
  [[nodiscard]] const Mat6 *constant_linear_damping() const override { return &d_; }

private:
  Mat6 d_;
};

/// A load given by a user function (for models outside rbd and for tests).
class FunctionLoad final : public Load {
public:
  using Function = std::function<Wrench(double t, const BodyState &state)>;
  FunctionLoad(std::string name, Function function);
  [[nodiscard]] Wrench wrench(double t, const BodyState &state) const override {
    return function_(t, state);
  }
  [[nodiscard]] std::string name() const override { return name_; }

private:
  std::string name_;
  Function function_;
};

} // namespace vtank::rbd
