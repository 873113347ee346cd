#pragma once
/// The discretised form of one transport equation for a field ψ (after OpenFOAM's fvMatrix):
/// Σ_terms ∫ term dV ≈ A ψ − b, A = diag + off-diagonals (one pair per coupled face) plus a
/// component-wise diagonal from boundary conditions, b the source.
#include "vtank/fv/vol_field.hpp"
#include "vtank/linalg/csr_matrix.hpp"
#include "vtank/linalg/linear_solver.hpp"

#include <array>
#include <span>
#include <vector>

namespace vtank::fv {

template <class T> class FvMatrix {
public:
  /// Own storage for every coefficient.
  explicit FvMatrix(VolField<T> &psi);
  /// Off-diagonals kept in `offdiag` (a matrix on fv_mesh().pattern()) at the pattern's face
  /// positions, so that a caller who solves with that CsrMatrix has one copy of them (8 B per
  /// entry less). The matrix must outlive this FvMatrix; its values are zeroed here, and its
  /// diagonal positions are left to the caller. Requires FvMesh::one_entry_per_face() (two faces
  /// between the same cells share one entry): RunError otherwise.
  FvMatrix(VolField<T> &psi, linalg::CsrMatrix &offdiag);
  /// A copy owns its coefficients (off-diagonals copied out of a shared CsrMatrix).
  FvMatrix(const FvMatrix &other);
  FvMatrix(FvMatrix &&) noexcept = default;
  FvMatrix &operator=(const FvMatrix &) = delete;
  FvMatrix &operator=(FvMatrix &&) = delete;
  ~FvMatrix() = default;

  [[nodiscard]] VolField<T> &psi() const { return *psi_; }
  [[nodiscard]] const FvMesh &fv_mesh() const { return psi_->fv_mesh(); }
  /// Owned-cell diagonal and source.
  std::vector<double> diag;
  std::vector<T> source;
  /// Component-wise boundary diagonal, one entry per cell of fv_mesh().boundary_cells() (the
  /// only cells where it is non-zero): 24 B per boundary cell instead of per cell.
  std::vector<T> boundary_diag;
  /// Vector equations: the components whose explicit face terms (the deferred convection
  /// correction, the non-orthogonal Laplacian correction on coupled faces) fvm::add_div and
  /// fvm::add_laplacian assemble; a component set false gets none of them in its source (the
  /// out-of-plane velocity of a 2-D mesh, which is not solved). Kept by set_zero(); all by
  /// default. Scalar equations have one component, always assembled.
  std::array<bool, 3> assembled_components{true, true, true};

  /// Off-diagonals of coupled face i (index into FvMesh::coupled_faces()): a(owner, nbr) and
  /// a(nbr, owner). lower(i) is 0 for a halo neighbour when the values live in a CsrMatrix.
  [[nodiscard]] double upper(std::size_t i) const {
    if (ext_ == nullptr)
      return upper_[i];
    return ext_vals_[static_cast<std::size_t>(ext_pat_->upper_pos(static_cast<Index>(i)))];
  }
  [[nodiscard]] double lower(std::size_t i) const {
    if (ext_ == nullptr)
      return lower_[i];
    const auto l = ext_pat_->lower_pos(static_cast<Index>(i));
    return l >= 0 ? ext_vals_[static_cast<std::size_t>(l)] : 0.0;
  }
  /// a(owner, nbr) += u, a(nbr, owner) += l for coupled face i (l dropped for a halo neighbour
  /// when the values live in a CsrMatrix: that row is another rank's).
  void add_off_diag(std::size_t i, double u, double l) {
    if (ext_ == nullptr) {
      upper_[i] += u;
      lower_[i] += l;
      return;
    }
    ext_vals_[static_cast<std::size_t>(ext_pat_->upper_pos(static_cast<Index>(i)))] += u;
    const auto lp = ext_pat_->lower_pos(static_cast<Index>(i));
    if (lp >= 0)
      ext_vals_[static_cast<std::size_t>(lp)] += l;
  }
  [[nodiscard]] std::size_t n_off_diag() const { return n_faces_; }
  /// True when the off-diagonals live in a caller's CsrMatrix.
  [[nodiscard]] bool shares_off_diag() const { return ext_ != nullptr; }
  /// boundary_diag[slot of boundary face f's owner] += v (f on a non-coupled, non-empty patch).
  void add_boundary_diag(Index f, const T &v) {
    boundary_diag[static_cast<std::size_t>(fv_mesh().boundary_slot(f))] += v;
  }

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
  std::size_t n_faces_;
  std::vector<double> upper_, lower_; ///< own off-diagonals (empty when shared)
  linalg::CsrMatrix *ext_ = nullptr;  ///< the CsrMatrix holding the off-diagonals, if any
  std::span<double> ext_vals_;
  const linalg::CsrPattern *ext_pat_ = nullptr;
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
