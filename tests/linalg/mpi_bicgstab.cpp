// vtank's own BiCGStab + ILU(0) / DILU on N ranks (slabs of a structured grid, rank-local
// factors = block Jacobi, halo exchange in the products, MPI_Allreduce in the inner products):
// the distributed solve meets the tolerance and gives the serial solution to it, for the SPD
// Poisson and a non-symmetric upwind matrix; solve_components on N ranks equals three separate
// distributed solves bit for bit; PETSc is never initialised. Run by ctest on 1 and 2 ranks:
//   mpiexec -n 2 build/tests/linalg/linalg_mpi_bicgstab
#include "slab_grid.hpp"
#include "vtank/linalg/linear_solver.hpp"
#include "vtank/linalg/petsc_session.hpp"
#include "vtank/par/communicator.hpp"

#include <cmath>
#include <cstdio>

using namespace vtank;
using namespace vtank::linalg;

namespace {

constexpr int nx = 11, ny = 9, nz = 14;

SolverOptions options(const char *pc, double tol) {
  SolverOptions o;
  o.solver = "bicgstab";
  o.preconditioner = pc;
  o.tolerance = tol;
  o.max_iter = 2000;
  return o;
}

} // namespace

int main(int argc, char **argv) {
  par::MpiSession mpi(&argc, &argv);
  const auto comm = par::Communicator::world();
  const auto g = test::grid_faces(nx, ny, nz);
  int failures = 0;
  for (const char *pc : {"ilu", "dilu"}) {
    for (const double c : {0.0, 1.5}) {
      const auto serial = test::build_slab(g, nx, ny, nz, c, MPI_COMM_SELF, 0, 1);
      const auto dist =
          test::build_slab(g, nx, ny, nz, c, comm.mpi_comm(), comm.rank(), comm.size());
      std::vector<double> xs(serial.b.size(), 0.0), xd(dist.b.size(), 0.0);
      const auto rs = LinearSolver(options(pc, 1e-11)).solve(*serial.a, serial.b, xs, "s");
      const auto rd = LinearSolver(options(pc, 1e-11)).solve(*dist.a, dist.b, xd, "d");
      double diff = 0.0;
      for (std::size_t i = 0; i < xd.size(); ++i)
        diff = std::max(diff, std::abs(xd[i] - xs[static_cast<std::size_t>(dist.row_start) + i]));
      diff = comm.max(diff);
      // Three components with diagonals a_ii (1 + k/2) (DILU: per component; ILU(0): equal).
      const auto &pat = *dist.pattern;
      const auto n = static_cast<std::size_t>(pat.n_rows());
      const bool dilu = std::string(pc) == "dilu";
      std::vector<double> diag3(3 * n), b3(3 * n), x3(3 * n, 0.0);
      for (std::size_t i = 0; i < n; ++i)
        for (std::size_t k = 0; k < 3; ++k) {
          diag3[3 * i + k] = dist.a->diag(static_cast<Index>(i)) * (dilu ? 1.0 + 0.5 * k : 1.0);
          b3[3 * i + k] = dist.b[i] * (1.0 + static_cast<double>(k));
        }
      CsrMatrix a3 = *dist.a;
      const auto r3 =
          LinearSolver(options(pc, 1e-9)).solve_components(a3, diag3, b3, x3, {true, true, true});
      int bad = 0;
      LinearSolver one(options(pc, 1e-9));
      for (std::size_t k = 0; k < 3; ++k) {
        auto vals = a3.values();
        std::vector<double> bk(n), xk(n, 0.0);
        for (std::size_t i = 0; i < n; ++i) {
          vals[static_cast<std::size_t>(pat.diag_pos(static_cast<Index>(i)))] = diag3[3 * i + k];
          bk[i] = b3[3 * i + k];
        }
        const auto r1 = one.solve(a3, bk, xk, "U");
        bad += r1.iterations != r3[k].iterations || r1.final_residual != r3[k].final_residual ||
               !r3[k].converged;
        for (std::size_t i = 0; i < n; ++i)
          bad += xk[i] != x3[3 * i + k];
      }
      const auto component_errors = comm.sum(std::int64_t{bad});
      // Normalised residual 1e-11 on both: the solutions (O(0.1–10)) agree to ~1e-8.
      const bool ok = rs.converged && rd.converged && rd.final_residual < 1e-11 && diff < 1e-8 &&
                      component_errors == 0 && !PetscSession::is_active();
      if (comm.is_root())
        std::printf("[mpi %d ranks] bicgstab+%s convection %.1f: iterations %d (serial %d), "
                    "final residual %.2e, max |x - x_serial| = %.2e, 3-component iterations "
                    "%d/%d/%d, differences to separate solves %lld %s\n",
                    comm.size(), pc, c, rd.iterations, rs.iterations, rd.final_residual, diff,
                    r3[0].iterations, r3[1].iterations, r3[2].iterations,
                    static_cast<long long>(component_errors), ok ? "ok" : "FAILED");
      failures += ok ? 0 : 1;
    }
  }
  return failures == 0 ? 0 : 1;
}
