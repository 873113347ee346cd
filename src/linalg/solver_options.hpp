#pragma once
/// Plain options of a linear solve (the case-file schema wraps this struct).
#include "vtank/core/config/schema.hpp"

#include <map>
#include <string>
#include <vector>

namespace vtank::linalg {

/// Krylov method + preconditioner + stopping rule of one equation's linear solves.
///
/// Residual: OpenFOAM's normalised 1-norm, r = Σ|b − A x| / (Σ|A x − A x̄| + Σ|b − A x̄| + 1e-20)
/// with x̄ the mean of the current x (OpenFOAM lduMatrix::normFactor). A solve stops when
/// r < tolerance, or r < rel_tol · r_initial, after at least min_iter iterations.
///
/// In a case file (keys declared by solver_options_schema()):
/// ```toml
/// [solvers.p]
/// solver = "cg"
/// preconditioner = "boomeramg"
/// tolerance = 1e-7
/// rel_tol = 0.01
/// ```
struct SolverOptions {
  /// cg | bicgstab | gmres | direct | symgs (symmetric Gauss–Seidel smoothing, no Krylov
  /// method and no preconditioner: OpenFOAM's smoothSolver + symGaussSeidel, see SmoothSolver)
  /// | amg (V-cycles of vtank's own aggregation AMG alone, like OpenFOAM's GAMG; AmgSolver)
  std::string solver = "cg";
  /// amg (own aggregation AMG, cg only) | boomeramg | gamg | bjacobi_ilu (PETSc) | ilu | dilu
  /// (bicgstab only) | jacobi | none. bicgstab + ilu / dilu run vtank's own BiCGStab with
  /// ILU(0) / DILU (BicgstabSolver, no PETSc; on several ranks rank-local factors = block
  /// Jacobi, like PETSc's bjacobi_ilu); ilu with cg or gmres is PETSc's ILU (bjacobi_ilu on
  /// several ranks).
  std::string preconditioner = "boomeramg";
  double tolerance = 1e-6; ///< absolute bound on the normalised residual (-)
  double rel_tol = 0.0;    ///< bound relative to the initial residual (-), 0 = off
  int max_iter = 1000;     ///< iteration cap; hitting it gives converged = false
  int min_iter = 0;        ///< iterations done even when already converged
  int gmres_restart = 30;  ///< GMRES restart length
  int n_sweeps = 1;        ///< symgs: sweeps between residual checks
  /// Krylov solvers: 0 or 1 = rebuild the preconditioner whenever the matrix values change;
  /// N > 1 = build it on one matrix and keep it for the next N − 1 changed matrices (rebuild
  /// every N changed matrices). The Krylov method always uses the current matrix, so the solve
  /// still meets the tolerance, only with a staler preconditioner.
  int reuse_preconditioner = 0;

  /// Checks names and ranges; InputError naming key and the valid choices otherwise.
  void validate(const std::string &key_path = "solver") const;
  /// False when the solve runs on vtank's own code alone (symgs, amg, cg + amg): no PETSc.
  [[nodiscard]] bool uses_petsc() const;
  /// True for bicgstab + ilu / dilu: vtank's own BicgstabSolver (docs/linalg-krylov.md).
  [[nodiscard]] bool uses_own_bicgstab() const;
  /// Valid names of `solver` and `preconditioner`.
  static const std::vector<std::string> &solver_names();
  static const std::vector<std::string> &preconditioner_names();
  /// Options from key/value strings (e.g. command line "--solver p.tolerance=1e-8"). Unknown keys
  /// and unknown values → InputError with "did you mean".
  static SolverOptions from_map(const std::map<std::string, std::string> &values,
                                const std::string &key_path = "solver");
  /// Defaults by usage: "symmetric" (CG + vtank's own AMG, docs/linalg-amg.md) or "asymmetric"
  /// (BiCGStab + bjacobi-ILU).
  static SolverOptions symmetric_default();
  static SolverOptions asymmetric_default();
};

/// The declared case-file keys of SolverOptions (defaults: CG + BoomerAMG, 1e-6).
const config::Schema<SolverOptions> &solver_options_schema();
/// Why o.solver ignores o.preconditioner (symgs takes none, amg only its own), or "" when it is
/// used. The schema refuses an explicit preconditioner of the input for such a solver; callers
/// that merge defaults under the user's keys (whose copied nodes lose their source position)
/// check the user's own table with it.
[[nodiscard]] std::string ignored_preconditioner(const SolverOptions &o);

/// The nearest of `choices` to `word` by edit distance (for "did you mean" messages).
std::string nearest_name(const std::string &word, const std::vector<std::string> &choices);

} // namespace vtank::linalg
