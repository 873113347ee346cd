#pragma once
/// Implicit finite-volume operators (into an FvMatrix), reading like the equations:
///   auto eqn = fvm::ddt(time, T) + fvm::div(F, T, *scheme) - fvm::laplacian(gamma, T) == q;
///   eqn.solve(solver);
/// Every operator integrates its term over the cell (∫ term dV ≈ A ψ − b). ψ's boundary values
/// and coefficients must be current (VolField::correct_boundary_conditions; FvMatrix::solve
/// refreshes them). Explicit corrections (non-orthogonal, deferred convection) use the current ψ,
/// so they converge with outer iterations.
#include "vtank/fv/convection_scheme.hpp"
#include "vtank/fv/fv_matrix.hpp"
#include "vtank/fv/gradient.hpp"
#include "vtank/fv/time_state.hpp"

#include <string_view>

namespace vtank::fv {

/// Laplacian scheme: "corrected" (over-relaxed non-orthogonal correction, Jasak 1996 §3.6),
/// "uncorrected", or "limited <ψ>" (correction ≤ ψ/(1 − ψ) × the orthogonal part), with the
/// gradient scheme used for the face gradient of the correction.
struct LaplacianScheme {
  enum class Correction { corrected, uncorrected, limited };
  Correction correction = Correction::corrected;
  double limit = 1.0;
  GradientScheme gradient{};
  [[nodiscard]] static LaplacianScheme parse(std::string_view spec,
                                             std::string_view gradient_spec = "least_squares");
};

} // namespace vtank::fv

namespace vtank::fvm {

using fv::FvMatrix;
using fv::VolField;

/// ∫ ∇·(Γ ∇ψ) dV with Γ constant [SI].
template <class T>
[[nodiscard]] FvMatrix<T> laplacian(double gamma, VolField<T> &psi,
                                    const fv::LaplacianScheme &scheme = {});
/// a += ∫ ∇·(Γ ∇ψ) dV for the matrix's own field ψ = a.psi(), Γ constant (Γ < 0 subtracts the
/// term): the same coefficients as laplacian(), added face by face without a second matrix.
template <class T>
void add_laplacian(FvMatrix<T> &a, double gamma, const fv::LaplacianScheme &scheme = {});
/// As add_laplacian() with ∇ψ given (`grad`: fv::gradient(a.psi(), scheme.gradient), n_total_cells
/// entries; unused and may be empty for "uncorrected"), so that a caller that also needs ∇ψ for
/// convection computes it once.
template <class T>
void add_laplacian(FvMatrix<T> &a, double gamma, const fv::LaplacianScheme &scheme,
                   const std::vector<fv::Gradient<T>> &grad);
/// ∫ ∇·(Γ ∇ψ) dV with Γ_f per face (all faces).
template <class T>
[[nodiscard]] FvMatrix<T> laplacian(const std::vector<double> &gamma_faces, VolField<T> &psi,
                                    const fv::LaplacianScheme &scheme = {});
/// ∫ ∇·(F ψ) dV = Σ_f F_f ψ_f with the face flux F (out of the owner, [m³/s] or [kg/s]): upwind
/// implicit plus the scheme's deferred correction (gradients by `gradient`).
template <class T>
[[nodiscard]] FvMatrix<T> div(const fv::FaceScalars &flux, VolField<T> &psi,
                              const fv::ConvectionScheme &scheme,
                              const fv::GradientScheme &gradient = {});
/// a += div(flux, a.psi(), scheme, ·) with ∇ψ given (`grad`: n_total_cells entries; unused and may
/// be empty when the scheme needs no gradient): the same coefficients, no second matrix.
template <class T>
void add_div(FvMatrix<T> &a, const fv::FaceScalars &flux, const fv::ConvectionScheme &scheme,
             const std::vector<fv::Gradient<T>> &grad);
/// ∫ ∂(ρψ)/∂t dV by the time state's scheme (moving meshes: old volumes from TimeState).
template <class T>
[[nodiscard]] FvMatrix<T> ddt(double rho, const fv::TimeState &time, VolField<T> &psi);
template <class T> [[nodiscard]] FvMatrix<T> ddt(const fv::TimeState &time, VolField<T> &psi) {
  return ddt(1.0, time, psi);
}
/// Implicit source ∫ c ψ dV with c per cell.
template <class T>
[[nodiscard]] FvMatrix<T> Sp(const std::vector<double> &coeff, VolField<T> &psi); // NOLINT
/// Explicit source ∫ s dV with s per cell (per volume).
template <class T>
[[nodiscard]] FvMatrix<T> Su(const std::vector<T> &s, VolField<T> &psi); // NOLINT

} // namespace vtank::fvm
