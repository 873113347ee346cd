#pragma once
/// Symmetric Gauss–Seidel smoothing solver on a CsrMatrix (OpenFOAM's smoothSolver with the
/// symGaussSeidel smoother), without PETSc.
#include "vtank/linalg/csr_halo.hpp"
#include "vtank/linalg/linear_solver.hpp"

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

private:
  /// Σ|b − A x| over all ranks (halo of x_ current).
  double residual_norm(const CsrMatrix &a, std::span<const double> b) const;
  void sweep(const CsrMatrix &a, std::span<const double> b, bool forward);
  std::shared_ptr<const CsrPattern> pattern_;
  CsrHalo halo_;
  std::vector<double> x_, inv_diag_;
};

} // namespace vtank::linalg
