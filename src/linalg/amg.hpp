#pragma once
/// vtank's own aggregation algebraic multigrid on CsrMatrix levels (no PETSc, no hypre).
#include "vtank/linalg/csr_halo.hpp"
#include "vtank/linalg/csr_matrix.hpp"

#include <memory>
#include <span>
#include <vector>

namespace vtank::linalg {

/// Unsmoothed-aggregation AMG hierarchy for symmetric (positive semi-)definite M-matrix-like
/// systems such as the FV pressure equation.
///
/// Coarsening: pairwise matching of each row with its strongest unmatched negative coupling if
/// that coupling is strong (|a_ij| >= 0.25 max_k |a_ik|), else joining the group of its
/// strongest neighbour (groups of at most 3), after Notay 2010, "An aggregation-based algebraic
/// multigrid method", ETNA 37, and OpenFOAM GAMG's face-area pair agglomeration. The matching
/// is applied 2 times per level on 2-D-like and 3 times on 3-D-like matrices (measured
/// aggregates of ~5 / ~10 cells). Aggregates never cross ranks; coarse couplings across ranks
/// use the halo cells' aggregate ids. Prolongation P is piecewise constant (the correction
/// scaled by 1.5); coarse matrices are Galerkin A_c = P^T A P (sums of fine entries).
/// Coarsening stops at <= 150 global rows or when a level shrinks by less than 1.5; a coarsest
/// level of <= 3000 rows is gathered to every rank and solved by a dense LDL^T factorisation
/// whose zero pivots (singular Neumann problems) are skipped (a symmetric generalised inverse),
/// a larger one by 10 symmetric Gauss–Seidel sweeps.
///
/// apply(): one cycle, forward Gauss–Seidel pre-smoothing from a zero guess and backward
/// Gauss–Seidel post-smoothing on every level, the coarse level visited twice (W-cycle) below
/// level 0 in 2-D and from level 0 in 3-D (the coarsest excepted) (processor-local sweeps with a
/// halo refresh, as SmoothSolver), so the cycle is a fixed symmetric linear operator and may
/// precondition CG. Collective over the matrix's communicator.
class AmgHierarchy {
public:
  /// Builds aggregates and coarse matrices for `a` (which must stay alive and unchanged until
  /// the next build/refresh). Throws RunError on a zero or negative diagonal.
  void build(const CsrMatrix &a);
  /// Keeps the aggregates and recomputes the Galerkin matrices, smoother diagonals and coarse
  /// factorisation from the new values of `a` (same pattern as the last build).
  void refresh(const CsrMatrix &a);
  /// z = M⁻¹ r by one cycle (owned entries; z need not be initialised).
  void apply(std::span<const double> r, std::span<double> z);
  /// M⁻¹ r by one cycle, returned as the fine level's own vector (owned entries), valid until
  /// the next cycle or build (no copy, no work vector in the caller).
  std::span<const double> apply(std::span<const double> r);

  [[nodiscard]] bool empty() const { return levels_.empty(); }
  [[nodiscard]] int n_levels() const { return static_cast<int>(levels_.size()); }
  /// Global rows of level l (level 0 = the fine matrix).
  [[nodiscard]] GlobalIndex global_rows(int l) const;
  /// Σ nnz of all levels / nnz of the fine level (operator complexity, over all ranks).
  [[nodiscard]] double operator_complexity() const;
  [[nodiscard]] const CsrPattern *fine_pattern() const {
    return levels_.empty() ? nullptr : levels_.front().pattern.get();
  }

private:
  struct Level {
    std::shared_ptr<const CsrPattern> pattern;
    std::unique_ptr<CsrMatrix> own; ///< coarse levels: the Galerkin matrix
    const CsrMatrix *a = nullptr;   ///< the level's matrix (fine: the caller's)
    CsrHalo halo;
    /// Aggregate (local index on the next level, owned then halo) of each local cell of this
    /// level, owned then halo; and the owned cells of each aggregate (CSR-like).
    std::vector<Index> agg, member_ptr, members;
    std::vector<double> inv_diag, x, b, r;
    /// W-cycle: first correction of a level; halo values before the last sweep (see cycle()).
    std::vector<double> e, halo_old;
    std::vector<Index> halo_rows; ///< owned rows with halo columns (distributed levels)
  };
  struct Coarsest {
    int n = 0;                       ///< global rows of the coarsest level
    std::vector<int> counts, displs; ///< rows per rank in global order
    std::vector<double> ldl;         ///< dense LDL^T, row-major n×n (L below, 1/D on diagonal)
    std::vector<double> rhs;
  };

  /// Coarse level from this level's aggregates: pattern (halo aggregates via the fine halo),
  /// aggregate members; values by galerkin().
  static Level make_coarse(Level &fine, std::vector<Index> agg_owned, Index n_coarse);
  static void galerkin(const Level &fine, CsrMatrix &coarse);
  static void set_smoother(Level &level, bool coarse);
  void factor_coarsest();
  void solve_coarsest(Level &level);
  /// One cycle from level l; with `residual`, f.r holds b − A x of the result on return (the
  /// W-cycle's second visit needs it), computed within the last sweep.
  void cycle(std::size_t l, bool residual = false);

  std::vector<Level> levels_;
  Coarsest coarsest_;
  int passes_ = 2;
};

/// Pairwise aggregation of the owned rows of `a` (n_passes matching passes composed), result:
/// aggregate id in [0, n_aggregates) of each owned row. Exposed for tests.
std::vector<Index> pairwise_aggregates(const CsrMatrix &a, int n_passes, Index &n_aggregates);

} // namespace vtank::linalg
