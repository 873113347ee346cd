#pragma once
/// Boundary conditions of cell-centred fields, linearised in the owner-cell value (after
/// OpenFOAM's value/gradient internal and boundary coefficients):
///   face value      φ_b   = vi ⊙ φ_P + vb
///   normal gradient ∂φ/∂n = gi ⊙ φ_P + gb        (⊙: component-wise for vectors)
/// with δ = 1/(n·(x_f − x_P)) the boundary delta coefficient. `fraction` is the prescribed-value
/// fraction (1 fixed value, 0 gradient type) that weights the non-orthogonal correction.
#include "vtank/fv/field_traits.hpp"
#include "vtank/fv/fv_mesh.hpp"
#include "vtank/fv/patch_value.hpp"

#include <memory>
#include <span>
#include <string>
#include <vector>

namespace vtank::fv {

/// Coefficients of one patch face (see the file comment); zero by default (`T{}` would leave an
/// Eigen vector uninitialised).
template <class T> struct FaceCoeffs {
  T vi = FieldTraits<T>::zero(), vb = FieldTraits<T>::zero(), gi = FieldTraits<T>::zero(),
    gb = FieldTraits<T>::zero();
  double fraction = 0.0;
};

/// What a condition sees: the FV mesh, the patch index and the current time [s].
struct PatchContext {
  const FvMesh &fv;
  Index patch;
  double time;
};

template <class T> class BoundaryCondition {
public:
  virtual ~BoundaryCondition() = default;
  /// Registered type name ("fixed_value", ...).
  [[nodiscard]] virtual std::string type() const = 0;
  /// Coefficients for each face of the patch; phi_p[i] is the owner value of face start + i.
  virtual void evaluate(const PatchContext &ctx, std::span<const T> phi_p,
                        std::span<FaceCoeffs<T>> out) const = 0;
};

/// φ_b = v(x, t).
template <class T> class FixedValue : public BoundaryCondition<T> {
public:
  explicit FixedValue(PatchValue<T> value, std::string type = "fixed_value")
      : value_(std::move(value)), type_(std::move(type)) {}
  [[nodiscard]] std::string type() const override { return type_; }
  void evaluate(const PatchContext &ctx, std::span<const T> phi_p,
                std::span<FaceCoeffs<T>> out) const override;

private:
  PatchValue<T> value_;
  std::string type_;
};

/// ∂φ/∂n = g(x, t) (outward normal). A fixed diffusive flux q = Γ g ("fixed_flux").
template <class T> class FixedGradient : public BoundaryCondition<T> {
public:
  explicit FixedGradient(PatchValue<T> gradient) : gradient_(std::move(gradient)) {}
  [[nodiscard]] std::string type() const override { return "fixed_gradient"; }
  void evaluate(const PatchContext &ctx, std::span<const T> phi_p,
                std::span<FaceCoeffs<T>> out) const override;

private:
  PatchValue<T> gradient_;
};

/// ∂φ/∂n = 0.
template <class T> class ZeroGradient : public BoundaryCondition<T> {
public:
  [[nodiscard]] std::string type() const override { return "zero_gradient"; }
  void evaluate(const PatchContext &ctx, std::span<const T> phi_p,
                std::span<FaceCoeffs<T>> out) const override;
};

/// φ_b = f v + (1 − f)(φ_P + g/δ), f ∈ [0, 1] the value fraction (OpenFOAM "mixed").
template <class T> class Mixed : public BoundaryCondition<T> {
public:
  Mixed(PatchValue<T> value, PatchValue<T> gradient, PatchValue<double> fraction)
      : value_(std::move(value)), gradient_(std::move(gradient)), fraction_(std::move(fraction)) {}
  [[nodiscard]] std::string type() const override { return "mixed"; }
  void evaluate(const PatchContext &ctx, std::span<const T> phi_p,
                std::span<FaceCoeffs<T>> out) const override;

private:
  PatchValue<T> value_, gradient_;
  PatchValue<double> fraction_;
};

/// Inflow (face flux < 0, into the domain): φ_b = v; outflow: zero gradient. The face flux
/// (per face, all faces, out of the owner) is borrowed and must outlive the condition.
template <class T> class InletOutlet : public BoundaryCondition<T> {
public:
  InletOutlet(PatchValue<T> inflow_value, const std::vector<double> &face_flux)
      : value_(std::move(inflow_value)), flux_(&face_flux) {}
  [[nodiscard]] std::string type() const override { return "inlet_outlet"; }
  void evaluate(const PatchContext &ctx, std::span<const T> phi_p,
                std::span<FaceCoeffs<T>> out) const override;

private:
  PatchValue<T> value_;
  const std::vector<double> *flux_;
};

/// Symmetry plane / slip wall: scalars zero gradient; vectors lose their normal component,
/// φ_b = φ_P − (n·φ_P) n (implicit in the tangential part, the normal part explicit).
template <class T> class Symmetry : public BoundaryCondition<T> {
public:
  explicit Symmetry(std::string type = "symmetry") : type_(std::move(type)) {}
  [[nodiscard]] std::string type() const override { return type_; }
  void evaluate(const PatchContext &ctx, std::span<const T> phi_p,
                std::span<FaceCoeffs<T>> out) const override;

private:
  std::string type_;
};

/// Names of the built-in condition types.
[[nodiscard]] const std::vector<std::string> &condition_types();

/// No-slip wall moving as a rigid body: u_b = v_c(t) + ω(t) × (x − r_c(t)) [m/s] with the
/// reference point r_c [m], its velocity v_c [m/s] and the angular velocity ω [rad/s].
[[nodiscard]] std::unique_ptr<BoundaryCondition<Vec3>>
moving_wall(std::function<Vec3(double)> centre, std::function<Vec3(double)> velocity,
            std::function<Vec3(double)> omega);

template <>
void Symmetry<double>::evaluate(const PatchContext &, std::span<const double>,
                                std::span<FaceCoeffs<double>>) const;
template <>
void Symmetry<Vec3>::evaluate(const PatchContext &, std::span<const Vec3>,
                              std::span<FaceCoeffs<Vec3>>) const;

extern template class FixedValue<double>;
extern template class FixedValue<Vec3>;
extern template class FixedGradient<double>;
extern template class FixedGradient<Vec3>;
extern template class ZeroGradient<double>;
extern template class ZeroGradient<Vec3>;
extern template class Mixed<double>;
extern template class Mixed<Vec3>;
extern template class InletOutlet<double>;
extern template class InletOutlet<Vec3>;
extern template class Symmetry<double>;
extern template class Symmetry<Vec3>;

} // namespace vtank::fv
