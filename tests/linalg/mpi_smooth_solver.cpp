// The symmetric Gauss–Seidel solver on N ranks (slabs of a structured grid, halo cells from
// CsrHalo): the halo exchange delivers the owners' values, and the distributed solve (block
// Jacobi across ranks) meets the tolerance and gives the serial solution and the distributed
// Krylov solution (CG+BoomerAMG, BiCGStab+block-Jacobi ILU), for the SPD Poisson and a
// non-symmetric upwind matrix; solve_components (three components per sweep) is bit-identical
// to separate distributed solves. Run by ctest on 1 and 2 ranks:  mpiexec -n 2
// build/tests/linalg/linalg_mpi_smooth_solver
#include "slab_grid.hpp"
#include "vtank/linalg/csr_halo.hpp"
#include "vtank/linalg/linear_solver.hpp"
#include "vtank/linalg/petsc_session.hpp"
#include "vtank/par/communicator.hpp"

#include <cmath>
#include <cstdio>
#include <map>

using namespace vtank;
using namespace vtank::linalg;

namespace {

constexpr int nx = 10, ny = 9, nz = 12;

SolverOptions options(const char *solver, const char *pc) {
  SolverOptions o;
  o.solver = solver;
  o.preconditioner = pc;
  o.tolerance = 1e-11;
  o.max_iter = 20000;
  return o;
}

} // namespace

int main(int argc, char **argv) {
  par::MpiSession mpi(&argc, &argv);
  int failures = 0;
  {
    PetscSession petsc;
    const auto comm = par::Communicator::world();
    const auto g = test::grid_faces(nx, ny, nz);
    for (const double c : {0.0, 1.5}) {
      const auto serial = test::build_slab(g, nx, ny, nz, c, MPI_COMM_SELF, 0, 1);
      const auto dist =
          test::build_slab(g, nx, ny, nz, c, comm.mpi_comm(), comm.rank(), comm.size());
      // Halo exchange: every halo entry receives the value its owner holds (here: the index).
      const auto &pat = *dist.pattern;
      std::vector<double> probe(static_cast<std::size_t>(pat.n_rows() + pat.n_halo()), -1.0);
      for (Index i = 0; i < pat.n_rows(); ++i)
        probe[static_cast<std::size_t>(i)] = static_cast<double>(dist.row_start + i);
      CsrHalo(pat).exchange(probe);
      int bad_halo = 0;
      for (Index h = 0; h < pat.n_halo(); ++h)
        bad_halo += probe[static_cast<std::size_t>(pat.n_rows() + h)] !=
                    static_cast<double>(pat.layout().halo_global[static_cast<std::size_t>(h)]);
      std::vector<double> xs(serial.b.size(), 0.0), xd(dist.b.size(), 0.0), xk(xd);
      const auto rs = LinearSolver(options("symgs", "none")).solve(*serial.a, serial.b, xs, "s");
      const auto rd = LinearSolver(options("symgs", "none")).solve(*dist.a, dist.b, xd, "d");
      const auto rk =
          LinearSolver(c == 0.0 ? options("cg", "boomeramg") : options("bicgstab", "bjacobi_ilu"))
              .solve(*dist.a, dist.b, xk, "k");
      double diff = 0.0, diff_k = 0.0;
      for (std::size_t i = 0; i < xd.size(); ++i) {
        const double ref = xs[static_cast<std::size_t>(dist.row_start) + i];
        diff = std::max(diff, std::abs(xd[i] - ref));
        diff_k = std::max(diff_k, std::abs(xk[i] - ref));
      }
      diff = comm.max(diff);
      diff_k = comm.max(diff_k);
      const auto halo_errors = comm.sum(std::int64_t{bad_halo});
      // Three components at once (solve_components, 3-value halo messages): bit-identical to
      // three distributed solves with the diagonals (a_ii · (1 + k/2)) written into the matrix.
      const auto n = static_cast<std::size_t>(pat.n_rows());
      std::vector<double> diag3(3 * n), b3(3 * n), x3(3 * n, 0.0);
      for (std::size_t i = 0; i < n; ++i)
        for (std::size_t k = 0; k < 3; ++k) {
          diag3[3 * i + k] = dist.a->diag(static_cast<Index>(i)) * (1.0 + 0.5 * k);
          b3[3 * i + k] = dist.b[i] * (1.0 + static_cast<double>(k));
        }
      CsrMatrix a3 = *dist.a;
      const auto r3 = LinearSolver(options("symgs", "none"))
                          .solve_components(a3, diag3, b3, x3, {true, true, true}, "U");
      int bad_components = 0;
      LinearSolver one(options("symgs", "none"));
      for (std::size_t k = 0; k < 3; ++k) {
        auto vals = a3.values();
        std::vector<double> bk(n), xk1(n, 0.0);
        for (std::size_t i = 0; i < n; ++i) {
          vals[static_cast<std::size_t>(pat.diag_pos(static_cast<Index>(i)))] = diag3[3 * i + k];
          bk[i] = b3[3 * i + k];
        }
        const auto r1 = one.solve(a3, bk, xk1, "U");
        bad_components += r1.iterations != r3[k].iterations ||
                          r1.final_residual != r3[k].final_residual || !r3[k].converged;
        for (std::size_t i = 0; i < n; ++i)
          bad_components += xk1[i] != x3[3 * i + k];
      }
      // In place: an x with room for the halo rows gives the same bits (no internal copy).
      std::vector<double> x3h(3 * (n + static_cast<std::size_t>(pat.n_halo())), 0.0);
      const auto r3h = LinearSolver(options("symgs", "none"))
                           .solve_components(a3, diag3, b3, x3h, {true, true, true}, "U");
      for (std::size_t k = 0; k < 3; ++k)
        bad_components += r3h[k].iterations != r3[k].iterations;
      for (std::size_t i = 0; i < 3 * n; ++i)
        bad_components += x3h[i] != x3[i];
      const auto component_errors = comm.sum(std::int64_t{bad_components});
      // 1e-11 normalised residual: the solutions (values O(0.1–10)) agree to ~1e-8.
      const bool ok = halo_errors == 0 && rs.converged && rd.converged && rk.converged &&
                      rd.final_residual < 1e-11 && diff < 1e-8 && diff_k < 1e-8 &&
                      component_errors == 0;
      if (comm.is_root()) {
        std::printf("[mpi %d ranks] convection %.1f: symgs sweeps %d (serial %d), final residual "
                    "%.2e, max |x - x_serial| = %.2e (Krylov %.2e, converged %d), halo "
                    "errors %lld, 3-component symgs sweeps %d/%d/%d, differences to separate "
                    "solves %lld %s\n",
                    comm.size(), c, rd.iterations, rs.iterations, rd.final_residual, diff, diff_k,
                    rk.converged ? 1 : 0, static_cast<long long>(halo_errors), r3[0].iterations,
                    r3[1].iterations, r3[2].iterations, static_cast<long long>(component_errors),
                    ok ? "ok" : "FAILED");
      }
      failures += ok ? 0 : 1;
    }
  }
  return failures == 0 ? 0 : 1;
}
