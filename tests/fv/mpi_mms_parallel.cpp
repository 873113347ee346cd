// The manufactured convection–diffusion problem solved on N MPI ranks (METIS partition, halo
// exchange, PETSc MPIAIJ) gives the serial solution cell by cell to solver tolerance, on
// distorted hex, tetrahedral and polyhedral meshes (least-squares and skewness-corrected Gauss
// gradients). Run by ctest with 1, 2 and 4 ranks:
//   mpiexec -n 4 build/tests/fv/fv_mms_parallel
#include "mms.hpp"
#include "vtank/linalg/petsc_session.hpp"
#include "vtank/mesh/partition.hpp"
#include "vtank/par/communicator.hpp"

#include <cstdio>

using namespace vtank;
using namespace vtank::fv::test;

int main(int argc, char **argv) {
  par::MpiSession mpi(&argc, &argv);
  int failures = 0;
  {
    linalg::PetscSession petsc;
    const auto comm = par::Communicator::world();
    struct Case {
      MeshKind kind;
      Index n;
      const char *scheme;
      const char *gradient = "least_squares";
    };
    for (const Case c :
         {Case{MeshKind::distorted, 6, "central"}, Case{MeshKind::tetrahedral, 4, "van_leer"},
          Case{MeshKind::polyhedral, 3, "linear_upwind"},
          Case{MeshKind::polyhedral, 3, "linear_upwind", "gauss_skew_corrected"}}) {
      const auto global = unit_cube(c.kind, c.n);
      std::vector<double> serial, local_values;
      const auto rs = solve_mms(global, c.scheme, {}, &serial, c.gradient);
      const auto local = mesh::distribute(global, comm, mesh::PartitionMethod::metis);
      const auto rp = solve_mms(local, c.scheme, {}, &local_values, c.gradient);
      double diff = 0.0;
      for (Index i = 0; i < local.n_cells(); ++i) {
        const auto g = static_cast<std::size_t>(local.global_cell(i));
        diff = std::max(diff, std::abs(local_values[static_cast<std::size_t>(i)] - serial[g]));
      }
      diff = comm.max(diff);
      const bool ok = diff < 1e-9 && std::abs(rp.error - rs.error) < 1e-9 * rs.error + 1e-12;
      if (comm.is_root()) {
        std::printf("[mpi %d ranks] %-11s %-13s %-20s cells %d: max |phi_par - phi_serial| = %.2e, "
                    "L2 error %.6e (serial %.6e), outer %d (serial %d) %s\n",
                    comm.size(), to_string(c.kind).c_str(), c.scheme, c.gradient, global.n_cells(),
                    diff, rp.error, rs.error, rp.outer_iterations, rs.outer_iterations,
                    ok ? "ok" : "FAILED");
      }
      failures += ok ? 0 : 1;
    }
  }
  return failures == 0 ? 0 : 1;
}
