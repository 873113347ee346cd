#pragma once
/// Explicit finite-volume operators (values per cell or per face, from the current fields).
#include "vtank/fv/fvm.hpp"

namespace vtank::fvc {

using fv::VolField;

/// ∇ψ per cell (Vec3 for scalars, Mat3 for vectors), halos exchanged.
template <class T>
[[nodiscard]] std::vector<fv::Gradient<T>> grad(const VolField<T> &psi,
                                                const fv::GradientScheme &scheme = {}) {
  return fv::gradient(psi, scheme);
}
/// Linear interpolation to all faces (boundary faces: the boundary value).
template <class T> [[nodiscard]] std::vector<T> interpolate(const VolField<T> &psi);
/// Face flux F_f = u_f·S_f [m³/s] of a velocity field (linear interpolation).
[[nodiscard]] fv::FaceScalars flux(const VolField<Vec3> &u);
/// Face flux of a velocity function u(x) evaluated at face centres (manufactured solutions).
[[nodiscard]] fv::FaceScalars flux(const fv::FvMesh &fv,
                                   const std::function<Vec3(const Vec3 &)> &u);
/// ∇·F per cell: Σ_f F_f / V_P [1/s for a volume flux].
[[nodiscard]] std::vector<double> div(const fv::FvMesh &fv, const fv::FaceScalars &flux);
/// Explicit ∇·(F ψ) per cell with the given scheme.
template <class T>
[[nodiscard]] std::vector<T> div(const fv::FaceScalars &flux, const VolField<T> &psi,
                                 const fv::ConvectionScheme &scheme,
                                 const fv::GradientScheme &gradient = {});
/// Explicit ∇·(Γ∇ψ) per cell, Γ constant.
template <class T>
[[nodiscard]] std::vector<T> laplacian(double gamma, const VolField<T> &psi,
                                       const fv::LaplacianScheme &scheme = {});
/// Volume-weighted integral Σ_P ψ_P V_P over the owned cells of all ranks.
[[nodiscard]] double domain_integral(const fv::FvMesh &fv, std::span<const double> cell_values);

} // namespace vtank::fvc
