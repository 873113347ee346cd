#pragma once
/// vtank's own BiCGStab with ILU(0) or DILU preconditioning on a CsrMatrix (no PETSc).
#include "vtank/linalg/csr_halo.hpp"
#include "vtank/linalg/ilu_preconditioner.hpp"
#include "vtank/linalg/linear_solver.hpp"

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <string_view>
#include <vector>

namespace vtank::linalg {

/// Right-preconditioned BiCGStab (van der Vorst 1992, SIAM J. Sci. Stat. Comput. 13(2), Alg. of
/// §3 with M⁻¹ applied on the right; Saad 2003, Alg. 7.7) for a non-symmetric A x = b, with
/// options.preconditioner "ilu" (ILU(0)) or "dilu" (IluPreconditioner). Right preconditioning
/// keeps the true residual b − A x as the recurrence's residual, so the stopping rule is the
/// one of every vtank solver (OpenFOAM-normalised 1-norm, tolerance / rel_tol / min_iter /
/// max_iter, SolverOptions), checked on the recursive residual after each half step (s) and each
/// full step (r); the reported final residual is recomputed from the returned x.
///
/// The factorisation is recomputed for every solve of a new matrix (another address or
/// CsrMatrix::state()) — nothing of the matrix values is kept between solves except the
/// factor's own copy — or every N-th changed matrix with reuse_preconditioner = N.
/// Distributed: rank-local factorisation (block Jacobi), halo exchange (CsrHalo) before each
/// product with A, MPI_Allreduce for the inner products and norms. Collective.
///
/// Breakdown: ρ = (r̂, r) = 0, (r̂, v) = 0 or ω = 0 with r ≠ 0 restarts the recurrence with the
/// shadow residual r̂ = r (the current residual); a breakdown again right after a restart ends
/// the solve with converged = false and reason "breakdown" (no throw, as LinearSolver's
/// contract). A zero pivot of the factorisation or a NaN throws RunError.
class BicgstabSolver {
public:
  SolveReport solve(const CsrMatrix &a, std::span<const double> b, std::span<double> x,
                    const SolverOptions &options, std::string_view field = "");
  /// LinearSolver::solve_components: the three components with A_k = off-diagonals of `a` +
  /// diag[3i + k], iterated together (one pass over the matrix per product and per
  /// preconditioner sweep for all components, one halo message and one MPI_Allreduce for all);
  /// each component has its own BiCGStab scalars and stopping rule and is frozen when it has
  /// converged, so the result equals three separate solves (bit for bit with DILU, and with
  /// ILU(0) where the three diagonals are equal). `a`'s diagonal is not read.
  std::array<SolveReport, 3> solve_components(const CsrMatrix &a, std::span<const double> diag,
                                              std::span<const double> b, std::span<double> x,
                                              std::array<bool, 3> active,
                                              const SolverOptions &options,
                                              std::string_view field = "U");

private:
  template <int NC>
  void run(const CsrMatrix &a, const double *diag, std::span<const double> b, std::span<double> x,
           const bool *active, const SolverOptions &o, SolveReport *rep, bool factor_now);
  /// True when a new factor is due (and counts the change for reuse_preconditioner).
  bool needs_factor(const CsrMatrix &a, const SolverOptions &o, bool components);

  std::shared_ptr<const CsrPattern> pattern_;
  CsrHalo halo_;
  IluPreconditioner precond_;
  const CsrMatrix *last_matrix_ = nullptr;
  std::uint64_t last_state_ = 0;
  int changes_since_factor_ = 0;
  bool last_was_components_ = false;
  bool matrix_changed_ = true;                       ///< the last needs_factor() saw a new matrix
  std::vector<double> diag1_;                        ///< solve(): the diagonal of a
  std::vector<double> diag_c_, b_c_, x_c_;           ///< solve_components: the active components
  std::vector<double> x_, r_, rhat_, p_, v_, y_, t_; ///< nc values per row (x_, y_: + halo)
};

} // namespace vtank::linalg
