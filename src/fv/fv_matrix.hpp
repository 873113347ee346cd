#pragma once
/// The discretised form of one transport equation for a field ψ (after OpenFOAM's fvMatrix):
/// Σ_terms ∫ term dV ≈ A ψ − b, A = diag + off-diagonals (one pair per coupled face) plus a
/// component-wise diagonal from boundary conditions, b the source.
#include "vtank/fv/vol_field.hpp"
#include "vtank/linalg/linear_solver.hpp"

#include <vector>

namespace vtank::fv {

template <class T> class FvMatrix {
public:
  explicit FvMatrix(VolField<T> &psi);

  [[nodiscard]] VolField<T> &psi() const { return *psi_; }
  [[nodiscard]] const FvMesh &fv_mesh() const { return psi_->fv_mesh(); }
  /// Owned-cell diagonal, off-diagonals indexed like FvMesh::coupled_faces() (upper: row owner,
  /// lower: row neighbour), component-wise boundary diagonal, and source.
  std::vector<double> diag, upper, lower;
  std::vector<T> boundary_diag, source;

  /// Zeroes every coefficient and the source in place (the storage is kept for reassembly).
  void set_zero();
  FvMatrix &operator+=(const FvMatrix &other);
  FvMatrix &operator-=(const FvMatrix &other);
  FvMatrix &operator*=(double s);
  FvMatrix operator-() const;
  /// Adds an explicit per-volume term s (value per cell, SI per m³) to the right-hand side.
  FvMatrix &add_source(const std::vector<T> &per_volume);

  /// Implicit under-relaxation (Patankar): diag ← diag/α, b += (1 − α)/α diag ψ.
  void relax(double alpha);
  /// Residual per cell b − A ψ (owned cells; halo values of ψ must be current).
  [[nodiscard]] std::vector<T> residual() const;

  /// Solves for ψ (each component with its own solve), then refreshes ψ's halos and boundary
  /// values at ψ.time(). The system is negated when the diagonal is negative (laplacian form)
  /// so that CG/AMG see a positive definite matrix. Returns one report per component.
  std::vector<linalg::SolveReport> solve(linalg::LinearSolver &solver);

private:
  VolField<T> *psi_;
};

template <class T> FvMatrix<T> operator+(FvMatrix<T> a, const FvMatrix<T> &b) { return a += b; }
template <class T> FvMatrix<T> operator-(FvMatrix<T> a, const FvMatrix<T> &b) { return a -= b; }
template <class T> FvMatrix<T> operator*(double s, FvMatrix<T> a) { return a *= s; }
/// M == s: the equation M = s with s an explicit per-volume source field.
template <class T> FvMatrix<T> operator==(FvMatrix<T> a, const std::vector<T> &s) {
  return a.add_source(s);
}
/// M == N: the equation M − N = 0.
template <class T> FvMatrix<T> operator==(FvMatrix<T> a, const FvMatrix<T> &b) { return a -= b; }

extern template class FvMatrix<double>;
extern template class FvMatrix<Vec3>;

} // namespace vtank::fv
