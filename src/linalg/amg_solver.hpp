#pragma once
/// Conjugate gradients preconditioned by vtank's own aggregation AMG, or AMG cycles alone
/// (OpenFOAM's GAMG solver), on a CsrMatrix without PETSc.
#include "vtank/linalg/amg.hpp"
#include "vtank/linalg/linear_solver.hpp"

#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

namespace vtank::linalg {

/// Solves a symmetric A x = b with options.solver = "cg" (PCG, Saad 2003, "Iterative Methods
/// for Sparse Linear Systems", Alg. 9.1, one AmgHierarchy cycle per iteration) or "amg"
/// (stationary cycle iteration x += M⁻¹(b − A x)). Same stopping rule and OpenFOAM-normalised
/// residual as LinearSolver (SolverOptions), checked after every iteration on the recursively
/// updated residual; the final residual is recomputed explicitly.
///
/// Set-up: a new matrix (other address or CsrMatrix::state(), and values whose fingerprint
/// differs: a reassembled but equal matrix, e.g. PISO's second corrector, keeps everything)
/// gets new aggregates; with
/// reuse_preconditioner = N > 1 the aggregates are kept for N − 1 further matrices and only the
/// Galerkin coarse matrices are recomputed from the new values (refresh). Throws RunError for a
/// matrix that is not symmetric (face pairs a_ij, a_ji differing by more than 1e-10 relative;
/// checked on owned faces), a non-positive diagonal, or a NaN. Collective.
class AmgSolver {
public:
  SolveReport solve(const CsrMatrix &a, std::span<const double> b, std::span<double> x,
                    const SolverOptions &options, std::string_view field = "");
  [[nodiscard]] const AmgHierarchy &hierarchy() const { return amg_; }

private:
  /// Σ|b − A x| over all ranks, r = b − A x (x_ holds owned + halo, halo current).
  double residual(const CsrMatrix &a, std::span<const double> b);
  void prepare(const CsrMatrix &a, const SolverOptions &o, SolveReport &rep);

  AmgHierarchy amg_;
  std::shared_ptr<const CsrPattern> pattern_;
  CsrHalo halo_;
  const CsrMatrix *last_matrix_ = nullptr;
  std::uint64_t last_state_ = 0, last_fingerprint_ = 0;
  int changes_since_build_ = 0;
  std::vector<double> x_, r_, p_, q_;
};

/// True if every owned face has a_ij = a_ji to 1e-10 of max(|a_ij|, |a_ji|) (on all ranks).
bool is_symmetric(const CsrMatrix &a);

} // namespace vtank::linalg
