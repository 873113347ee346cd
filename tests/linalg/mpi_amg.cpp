// vtank's own aggregation AMG (cg + amg) on N ranks: slabs of a structured grid, aggregates
// rank-local, coarse couplings across ranks through the halo cells' aggregate ids, coarsest
// level gathered. The distributed solve meets the tolerance and equals the serial CG+AMG
// solution, for Dirichlet and closed-domain (singular) Poisson matrices; PETSc is never
// initialised. Run by ctest on 1 and 2 ranks:  mpiexec -n 2 build/tests/linalg/linalg_mpi_amg
#include "slab_grid.hpp"
#include "vtank/linalg/amg_solver.hpp"
#include "vtank/linalg/linear_solver.hpp"
#include "vtank/linalg/petsc_session.hpp"
#include "vtank/par/communicator.hpp"

#include <cmath>
#include <cstdio>

using namespace vtank;
using namespace vtank::linalg;

namespace {

constexpr int nx = 26, ny = 21, nz = 30;

/// c: unused convection (0, the matrix stays symmetric); neumann: no wall terms (singular).
test::Local build(const test::GridFaces &g, double c, bool neumann, MPI_Comm comm, int rank,
                  int size) {
  return test::build_slab(g, nx, ny, nz, c, comm, rank, size, neumann);
}

SolverOptions options() {
  SolverOptions o;
  o.solver = "cg";
  o.preconditioner = "amg";
  o.tolerance = 1e-12;
  o.max_iter = 200;
  return o;
}

/// Removes the global mean of the right side (consistency of the singular system).
void remove_mean(std::vector<double> &b, const par::Communicator *comm, GlobalIndex n_global) {
  double s = 0.0;
  for (double v : b)
    s += v;
  s = (comm ? comm->sum(s) : s) / static_cast<double>(n_global);
  for (auto &v : b)
    v -= s;
}

} // namespace

int main(int argc, char **argv) {
  par::MpiSession mpi(&argc, &argv);
  int failures = 0;
  const auto comm = par::Communicator::world();
  const auto g = test::grid_faces(nx, ny, nz);
  for (const bool neumann : {false, true}) {
    auto serial = build(g, 0.0, neumann, MPI_COMM_SELF, 0, 1);
    auto dist = build(g, 0.0, neumann, comm.mpi_comm(), comm.rank(), comm.size());
    if (neumann) {
      remove_mean(serial.b, nullptr, g.n_cells);
      remove_mean(dist.b, &comm, g.n_cells);
    }
    std::vector<double> xs(serial.b.size(), 0.0), xd(dist.b.size(), 0.0);
    AmgSolver amg_s, amg_d;
    const auto rs = amg_s.solve(*serial.a, serial.b, xs, options(), "s");
    const auto rd = amg_d.solve(*dist.a, dist.b, xd, options(), "d");
    // Closed domain: compare up to the constant (global means removed).
    double ms = 0.0, md = 0.0;
    if (neumann) {
      for (double v : xs)
        ms += v;
      for (double v : xd)
        md += v;
      ms /= static_cast<double>(xs.size());
      md = comm.sum(md) / static_cast<double>(g.n_cells);
    }
    double diff = 0.0, scale = 0.0;
    for (std::size_t i = 0; i < xd.size(); ++i) {
      const double ref = xs[static_cast<std::size_t>(dist.row_start) + i] - ms;
      diff = std::max(diff, std::abs(xd[i] - md - ref));
      scale = std::max(scale, std::abs(ref));
    }
    diff = comm.max(diff);
    scale = comm.max(scale);
    const int levels = amg_d.hierarchy().n_levels();
    const bool ok = rs.converged && rd.converged && rd.final_residual < 1e-12 &&
                    diff < 1e-8 * scale && levels >= 3 && !PetscSession::is_active();
    if (comm.is_root()) {
      std::printf("[mpi %d ranks] %s: cg+amg iterations %d (serial %d), levels %d, final "
                  "residual %.2e, max |x - x_serial| / max |x| = %.2e %s\n",
                  comm.size(), neumann ? "closed domain" : "Dirichlet", rd.iterations,
                  rs.iterations, levels, rd.final_residual, diff / scale, ok ? "ok" : "FAILED");
    }
    failures += ok ? 0 : 1;
  }
  return failures == 0 ? 0 : 1;
}
