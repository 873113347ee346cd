#pragma once
/// Incomplete LU preconditioners on a CsrMatrix (ILU(0) and diagonal-only DILU), rank-local.
#include "vtank/linalg/csr_matrix.hpp"

#include <memory>
#include <span>
#include <string>
#include <vector>

namespace vtank::linalg {

/// M ≈ A from the owned block of A (halo columns dropped: block Jacobi across ranks), applied to
/// one to three interleaved components (row i component k at [nc i + k]).
///
/// - ILU(0): the LU factors of A restricted to A's sparsity pattern (Saad 2003, "Iterative
///   Methods for Sparse Linear Systems", Alg. 10.4, IKJ variant); the factor is a copy of the
///   owned values (8 B per entry), so no reference to the matrix values is kept between solves.
/// - DILU: M = (D* + L) D*⁻¹ (D* + U) with L, U the strict lower/upper parts of A itself and the
///   modified diagonal d*_i = a_ii − Σ_{j<i} a_ij a_ji / d*_j (OpenFOAM's DILUPreconditioner;
///   Pommerell 1992). Set-up is one pass and n values per component; it equals ILU(0) whenever
///   the row patterns of A have no triangles (structured hexahedral meshes, any tridiagonal
///   matrix), and on a tridiagonal matrix both are its exact LU factorisation.
///
/// Components: DILU keeps one modified diagonal per component (exact per component); ILU(0)
/// keeps one factor for all components, built on the components' common diagonal (the mean of
/// the active components' diagonals where they differ, e.g. at slip walls) — a preconditioner
/// only, the Krylov method always uses each component's own matrix.
class IluPreconditioner {
public:
  enum class Kind { ilu0, dilu };

  /// Builds M from the off-diagonal entries of `a` and the diagonal `diag` (nc values per owned
  /// row; a's own diagonal entries are not read); active[k] false: component k does not enter
  /// ILU(0)'s common diagonal (empty: all do). Throws RunError naming `field` on a zero or
  /// non-finite pivot.
  void factor(const CsrMatrix &a, std::span<const double> diag, int nc, Kind kind,
              std::span<const bool> active, const std::string &field);
  /// z = M⁻¹ r for nc interleaved components (owned rows; z may not alias r). `a` must be the
  /// matrix of the last factor() (DILU reads its off-diagonal values; with a kept, older
  /// factor it reads the current ones, which is still a valid preconditioner).
  void apply(const CsrMatrix &a, const double *r, double *z) const;

  [[nodiscard]] bool is_factored() const { return nc_ > 0; }
  [[nodiscard]] Kind kind() const { return kind_; }
  /// The inverse modified diagonal 1/d*_i (DILU) or 1/u_ii (ILU(0)), nc per row (ILU(0): 1).
  [[nodiscard]] std::span<const double> inverse_diagonal() const { return inv_diag_; }

private:
  void build_transpose(const CsrPattern &p);
  template <int NC> void factor_dilu(const CsrMatrix &a, const double *diag);
  void factor_ilu0(const CsrMatrix &a, const double *diag);
  template <int NC> void apply_dilu(const CsrMatrix &a, const double *r, double *z) const;
  template <int NC> void apply_ilu0(const double *r, double *z) const;

  std::shared_ptr<const CsrPattern> pattern_;
  std::vector<Position> transpose_; ///< DILU: position of a_ji for each owned a_ij (-1: none)
  std::vector<double> factor_;      ///< ILU(0): L (unit, strict lower) and U in A's pattern
  std::vector<double> inv_diag_;
  std::vector<Position> marker_; ///< ILU(0) set-up work: position of column c in the row
  /// ILU(0) as applied: each row's owned strict lower (L) and upper (U) entries packed in row
  /// order, so that the triangular solves read no diagonal positions, halo columns or branches.
  /// The columns and source positions follow the pattern (built once per pattern), the values
  /// each factor().
  struct PackedTriangle {
    std::vector<Position> row_ptr, source;
    std::vector<Index> cols;
    std::vector<double> values;
  };
  PackedTriangle lower_, upper_;
  void pack_triangles();
  std::string field_;
  Kind kind_ = Kind::dilu;
  int nc_ = 0;
};

} // namespace vtank::linalg
