#include "vtank/linalg/solver_options.hpp"

namespace vtank::linalg {

std::string ignored_preconditioner(const SolverOptions &o) {
  if ((o.solver == "symgs" && o.preconditioner != "none") ||
      (o.solver == "amg" && o.preconditioner != "none" && o.preconditioner != "amg")) {
    return "solver = " + o.solver + " takes no preconditioner ('" + o.preconditioner +
           "' would be ignored); remove the key or set \"none\"";
  }
  return {};
}

const config::Schema<SolverOptions> &solver_options_schema() {
  static const config::Schema<SolverOptions> schema = [] {
    using O = SolverOptions;
    config::Schema<O> s("linear solver", "Krylov method, preconditioner and stopping rule of one "
                                         "equation's linear solves (PETSc KSP; residual "
                                         "normalised as in OpenFOAM)");
    s.text("solver", &O::solver)
        .one_of(O::solver_names())
        .defaults("cg")
        .doc("Krylov method (direct = LU; symgs = symmetric Gauss-Seidel sweeps, no "
             "preconditioner, like OpenFOAM's smoothSolver; amg = cycles of vtank's own "
             "aggregation AMG alone, like OpenFOAM's GAMG)");
    s.text("preconditioner", &O::preconditioner)
        .one_of(O::preconditioner_names())
        .defaults("boomeramg")
        .doc("preconditioner (boomeramg = hypre algebraic multigrid; amg = vtank's own "
             "aggregation AMG, with solver = cg, no PETSc; ilu = ILU(0) and dilu = diagonal "
             "incomplete LU as OpenFOAM's DILU: with solver = bicgstab vtank's own BiCGStab, "
             "no PETSc, rank-local factors on several ranks (block Jacobi); bjacobi_ilu = "
             "PETSc's block-Jacobi ILU(0); ilu with cg/gmres = PETSc's ILU)");
    s.number("tolerance", &O::tolerance)
        .non_negative()
        .defaults(1e-6)
        .doc("bound on the normalised residual");
    s.number("rel_tol", &O::rel_tol)
        .range(0.0, 1.0)
        .defaults(0.0)
        .doc("bound relative to the initial residual, 0 = off");
    s.integer("max_iter", &O::max_iter).at_least(1).defaults(1000).doc("iteration cap");
    s.integer("min_iter", &O::min_iter).non_negative().defaults(0).doc("iterations always done");
    s.integer("gmres_restart", &O::gmres_restart).at_least(1).defaults(30).doc("GMRES restart");
    s.integer("n_sweeps", &O::n_sweeps)
        .at_least(1)
        .defaults(1)
        .doc("symgs: sweeps between residual checks");
    s.integer("reuse_preconditioner", &O::reuse_preconditioner)
        .non_negative()
        .defaults(0)
        .doc("rebuild the preconditioner every N changed matrices (0 or 1: every time; amg: "
             "the aggregates are kept, the coarse matrices always follow the new values)");
    s.check([](const O &o, const config::Table &table) {
      if (o.tolerance == 0.0 && o.rel_tol == 0.0) {
        table.fail("tolerance", "tolerance and rel_tol are both 0: the solve could never stop");
      }
      if (o.rel_tol >= 1.0) {
        table.fail("rel_tol", "value must be < 1");
      }
      if (o.min_iter > o.max_iter) {
        table.fail("min_iter", "must not exceed max_iter");
      }
      // symgs takes no preconditioner, amg only its own: an explicit other one would be
      // silently ignored. Explicit = read from the input (a source position): neither the
      // schema default (boomeramg) nor a default a caller merged in (the flow case's U
      // defaults) counts.
      const toml::node *given = table.get("preconditioner");
      const std::string ignored = ignored_preconditioner(o);
      if (given != nullptr && given->source().begin.line > 0 && !ignored.empty())
        table.fail("preconditioner", ignored);
    });
    return s;
  }();
  return schema;
}

} // namespace vtank::linalg
