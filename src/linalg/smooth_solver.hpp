#pragma once
/// Symmetric Gauss–Seidel smoothing solver on a CsrMatrix (OpenFOAM's smoothSolver with the
/// symGaussSeidel smoother), without PETSc.
#include "vtank/linalg/csr_halo.hpp"
#include "vtank/linalg/linear_solver.hpp"

#include <array>
#include <memory>
#include <span>
#include <string_view>
#include <vector>

namespace vtank::linalg {

/// Solves A x = b by symmetric Gauss–Seidel sweeps (one forward then one backward sweep over the
/// owned rows), checking the OpenFOAM-normalised residual (SolverOptions) every n_sweeps sweeps
/// until r < tolerance or r < rel_tol · r_initial, at most max_iter sweeps, at least min_iter.
/// Distributed: processor-local sweeps with the halo values refreshed before each half-sweep
/// (block Jacobi across ranks, as OpenFOAM's processor interfaces). Converges for diagonally
/// dominant and for symmetric positive definite matrices (Saad 2003, "Iterative Methods for
/// Sparse Linear Systems", §4.2). Collective over the pattern's communicator.
class SmoothSolver {
public:
  /// `report.iterations` counts sweeps. Throws RunError on a zero diagonal or a non-finite
  /// residual. x: owned entries, initial guess in, solution out.
  SolveReport solve(const CsrMatrix &a, std::span<const double> b, std::span<double> x,
                    const SolverOptions &options, std::string_view field = "");

  /// The three components of a vector equation at once (e.g. momentum): component k solves
  /// A_k x_k = b_k, where A_k has the off-diagonal entries of `a` and the diagonal diag[3i + k]
  /// (a's own diagonal entries are not read). b, x, diag: 3 values per owned row, row i
  /// component k at [3i + k]. Components with active[k] false are left untouched (report with
  /// 0 iterations). Each component keeps its own stopping rule and sweep count, and the result
  /// is bit-identical to three solve() calls with the diagonal written into `a`, but each sweep
  /// reads the matrix once for all components and sends one halo message per neighbour.
  /// report[k].field = field + "xyz"[k]. If x has room for the halo rows too (3 (n_rows +
  /// n_halo) values, as a cell field with halo cells), the sweeps run in it (no copy; its halo
  /// entries are overwritten with the owners' values), else in an internal copy.
  std::array<SolveReport, 3> solve_components(const CsrMatrix &a, std::span<const double> diag,
                                              std::span<const double> b, std::span<double> x,
                                              std::array<bool, 3> active,
                                              const SolverOptions &options,
                                              std::string_view field = "U");

private:
  /// Σ|b − A x| over all ranks (halo of x_ current).
  double residual_norm(const CsrMatrix &a, std::span<const double> b) const;
  void sweep(const CsrMatrix &a, std::span<const double> b, bool forward);
  std::shared_ptr<const CsrPattern> pattern_;
  CsrHalo halo_;
  std::vector<double> x_, inv_diag_;
  std::vector<double> x3_, inv3_; ///< solve_components: 3 values per row (owned then halo)
  /// solve_components with one or two active components: theirs alone, nc values per row.
  std::vector<double> diag_c_, b_c_, inv_c_, xc_;
};

} // namespace vtank::linalg
