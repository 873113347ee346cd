// The solver on N MPI ranks (METIS partition, halo exchange, PETSc MPIAIJ) reproduces the serial
// solution cell by cell to solver tolerance: steady SIMPLE on a Re 100 lid-driven cavity (closed
// domain, pressure reference), the same with Anderson acceleration (its least squares are global
// reductions: every rank mixes with the same weights), and transient PISO in a channel with
// inlet, outlet and walls.
// Run by ctest on 1 and 2 ranks: mpiexec -n 2 build/tests/flow/flow_mpi_solver_parallel
#include "solver_fixtures.hpp"
#include "vtank/linalg/petsc_session.hpp"
#include "vtank/mesh/partition.hpp"
#include "vtank/par/communicator.hpp"

#include <cstdio>

using namespace vtank;
using namespace vtank::flow;
using namespace vtank::flow::test;

namespace {

struct Result {
  std::vector<Vec3> u;
  std::vector<double> p;
  double lid_force = 0.0; ///< viscous x-force on the lid per unit density [m⁴/s²]
  int steps = 0;
};

enum class Case { simple_cavity, accelerated_cavity, piso_channel };

Result run(const mesh::PolyMesh &mesh, Case which) {
  const bool cavity = which != Case::piso_channel;
  const fv::FvMesh fv(mesh);
  SolverSettings s;
  if (which == Case::accelerated_cavity)
    s.anderson_depth = 3;
  s.convection = "linear_upwind";
  std::vector<FlowBoundary> b;
  if (cavity) {
    s.algorithm = Algorithm::simple;
    s.reference_point = Vec3(0.5, 0.5, 0.0);
    b = cavity_boundaries(1.0);
  } else {
    s.algorithm = Algorithm::piso;
    s.dt = 0.05;
    s.time_scheme = "bdf2";
    FlowBoundary inlet{"inlet", FlowBoundaryType::velocity_inlet};
    inlet.velocity = fv::PatchValue<Vec3>(Vec3(1.0, 0.0, 0.0));
    b = {inlet,
         {"outlet", FlowBoundaryType::pressure_outlet},
         {"bottomWall", FlowBoundaryType::no_slip_wall},
         {"topWall", FlowBoundaryType::slip_wall}};
  }
  IncompressibleSolver solver(fv, cavity ? 0.01 : 0.05, b, tight(s));
  solver.initialise_fluxes();
  if (cavity) {
    solver.run_steady(1e-11, 3000);
  } else {
    for (int i = 0; i < 20; ++i)
      solver.advance();
  }
  Result r;
  r.steps = solver.step();
  const auto &m = mesh;
  r.u.assign(solver.velocity().values().begin(), solver.velocity().values().begin() + m.n_cells());
  r.p.assign(solver.pressure().values().begin(), solver.pressure().values().begin() + m.n_cells());
  const Index lid = m.find_patch(cavity ? "ymax" : "bottomWall");
  double f = 0.0;
  const auto &patch = m.patches()[static_cast<std::size_t>(lid)];
  for (Index face = patch.start; face < patch.end(); ++face) {
    const Vec3 ub = solver.velocity().boundary_value(face);
    f += solver.nu() * (ub.x() - solver.velocity()[m.owner(face)].x()) * fv.delta_coeff(face) *
         m.face_area_magnitude(face);
  }
  r.lid_force = fv.global_sum(f);
  return r;
}

} // namespace

int main(int argc, char **argv) {
  par::MpiSession mpi(&argc, &argv);
  int failures = 0;
  {
    linalg::PetscSession petsc;
    const auto comm = par::Communicator::world();
    for (const Case which : {Case::simple_cavity, Case::accelerated_cavity, Case::piso_channel}) {
      const bool cavity = which != Case::piso_channel;
      const auto global = cavity ? square(1.0, 16) : mesh::channel_2d(3.0, 1.0, 24, 8, 1.0, 0.1);
      const auto serial = run(global, which);
      const auto local = mesh::distribute(global, comm, mesh::PartitionMethod::metis);
      const auto par = run(local, which);
      double du = 0.0, dp = 0.0;
      for (Index i = 0; i < local.n_cells(); ++i) {
        const auto g = static_cast<std::size_t>(local.global_cell(i));
        const auto l = static_cast<std::size_t>(i);
        du = std::max(du, (par.u[l] - serial.u[g]).norm());
        dp = std::max(dp, std::abs(par.p[l] - serial.p[g]));
      }
      du = comm.max(du);
      dp = comm.max(dp);
      const double df = std::abs(par.lid_force - serial.lid_force);
      const bool ok = du < 1e-8 && dp < 1e-8 && df < 1e-9 * std::abs(serial.lid_force);
      if (comm.is_root()) {
        std::printf("[mpi %d ranks] %s: steps %d (serial %d), max |du| %.2e, |dp| %.2e, wall "
                    "force %.12f (serial %.12f) %s\n",
                    comm.size(),
                    which == Case::simple_cavity        ? "SIMPLE cavity"
                    : which == Case::accelerated_cavity ? "SIMPLE cavity, Anderson depth 3"
                                                        : "PISO channel",
                    par.steps, serial.steps, du, dp, par.lid_force, serial.lid_force,
                    ok ? "ok" : "FAILED");
      }
      failures += ok ? 0 : 1;
    }
  }
  return failures == 0 ? 0 : 1;
}
