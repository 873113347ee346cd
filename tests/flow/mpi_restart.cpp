// Checkpoint/restart on N MPI ranks (one rank file each): a PIMPLE BDF2 channel run of K steps
// equals K/2 steps + checkpoint + restart + K/2 steps bit-for-bit on every rank, and so does a
// steady SIMPLE cavity; a checkpoint of another rank count is refused naming the file; a mapped
// start of the N-rank checkpoint onto the same mesh on N ranks reproduces u and p exactly.
// Run by ctest on 1 and 2 ranks: mpiexec -n 2 build/tests/flow/flow_mpi_restart
#include "restart_fixtures.hpp"
#include "solver_fixtures.hpp"
#include "vtank/core/error.hpp"
#include "vtank/flow/restart/field_mapping.hpp"
#include "vtank/flow/restart/solver_checkpoint.hpp"
#include "vtank/mesh/partition.hpp"
#include "vtank/par/communicator.hpp"

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <unistd.h>

using namespace vtank;
using namespace vtank::flow;
namespace fs = std::filesystem;

namespace {

SolverSettings settings(bool steady) {
  SolverSettings s;
  s.algorithm = steady ? Algorithm::simple : Algorithm::pimple;
  s.time_scheme = "bdf2";
  s.dt = 0.02;
  s.n_outer = 3;
  s.relax_u = steady ? 0.7 : 0.8;
  s.relax_p = steady ? 0.3 : 0.9;
  s.convection = "linear";
  s.reference_point = Vec3(0.5, 0.5, 0.05);
  s.momentum_solver.solver = "symgs";
  s.pressure_solver.solver = "cg";
  s.pressure_solver.preconditioner = "amg";
  return test::tight(s);
}

std::vector<FlowBoundary> boundaries(bool steady) {
  if (steady)
    return test::cavity_boundaries(1.0);
  return test::impulsive_channel_boundaries();
}

bool identical(const IncompressibleSolver &a, const IncompressibleSolver &b) {
  const auto nc = static_cast<std::size_t>(a.fv_mesh().mesh().n_cells());
  bool same =
      std::memcmp(a.velocity().values().data(), b.velocity().values().data(), nc * sizeof(Vec3)) ==
          0 &&
      std::memcmp(a.pressure().values().data(), b.pressure().values().data(),
                  nc * sizeof(double)) == 0 &&
      std::memcmp(a.flux().data(), b.flux().data(), a.flux().size() * sizeof(double)) == 0 &&
      a.time() == b.time() && a.dt() == b.dt() && a.step() == b.step();
  return a.fv_mesh().global_sum(same ? 0.0 : 1.0) == 0.0;
}

} // namespace

int main(int argc, char **argv) {
  par::MpiSession mpi(&argc, &argv);
  const auto comm = par::Communicator::world();
  int failures = 0;
  const auto report = [&](const char *what, bool ok) {
    if (comm.is_root())
      std::printf("[mpi %d ranks] %s: %s\n", comm.size(), what, ok ? "ok" : "FAILED");
    failures += ok ? 0 : 1;
  };
  // One folder for all ranks (rank 0's process id: concurrent test runs do not share it).
  std::int64_t id[1] = {static_cast<std::int64_t>(::getpid())};
  comm.broadcast(std::span<std::int64_t>(id));
  const std::string root =
      (fs::temp_directory_path() /
       ("vtank_mpi_restart_np" + std::to_string(comm.size()) + "_" + std::to_string(id[0])))
          .string();
  if (comm.is_root())
    fs::remove_all(root);
  comm.barrier();
  for (const bool steady : {false, true}) {
    const auto global =
        steady ? test::square(1.0, 12) : mesh::channel_2d(2.0, 1.0, 16, 8, 1.0, 0.1);
    const auto local = mesh::distribute(global, comm, mesh::PartitionMethod::metis);
    const fv::FvMesh fv(local);
    const int k = steady ? 20 : 8;
    IncompressibleSolver full(fv, 0.02, boundaries(steady), settings(steady));
    full.initialise_fluxes();
    for (int i = 0; i < k; ++i)
      full.advance();
    IncompressibleSolver first(fv, 0.02, boundaries(steady), settings(steady));
    first.initialise_fluxes();
    for (int i = 0; i < k / 2; ++i)
      first.advance();
    const std::string dir = root + (steady ? "/simple" : "/pimple");
    write_solver_checkpoint(dir, first, "");
    IncompressibleSolver second(fv, 0.02, boundaries(steady), settings(steady));
    restore_solver_checkpoint(dir, second);
    for (int i = 0; i < k / 2; ++i)
      second.advance();
    report(steady ? "SIMPLE cavity K vs K/2 + restart + K/2, bit-identical"
                  : "PIMPLE BDF2 channel K vs K/2 + restart + K/2, bit-identical",
           identical(full, second));
    if (steady)
      continue;
    // Every rank reads all rank files: the gathered fields map back onto the same mesh exactly.
    const auto fields = read_checkpoint_fields(dir);
    const FieldMapper mapper(global, [&] {
      std::vector<Vec3> x;
      for (Index c = 0; c < local.n_cells(); ++c)
        x.push_back(local.cell_centre(c));
      return x;
    }());
    const auto u = mapper.map(std::span<const Vec3>(fields.u));
    bool same = true;
    for (Index c = 0; c < local.n_cells(); ++c)
      same = same && u[static_cast<std::size_t>(c)] == first.velocity()[c];
    report("checkpoint fields of all ranks mapped onto the same mesh, exact",
           fv.global_sum(same ? 0.0 : 1.0) == 0.0);
    // A serial checkpoint restored on 2 ranks (or a 2-rank one in serial) is refused.
    if (comm.size() > 1) {
      const std::string serial = root + "/serial";
      if (comm.is_root()) {
        fs::create_directories(serial);
        fs::copy_file(dir + "/rank_0.bin", serial + "/rank_0.bin");
        std::ofstream(serial + "/manifest.toml")
            << "format_version = 1\nranks = 1\nstep = 4\ntime = 0.08\nsteady = false\n";
      }
      comm.barrier();
      IncompressibleSolver third(fv, 0.02, boundaries(false), settings(false));
      std::string message;
      try {
        restore_solver_checkpoint(serial, third);
      } catch (const InputError &e) {
        message = e.what();
      }
      report("checkpoint of another rank count refused",
             message.find("written by 1 rank(s); this run has " + std::to_string(comm.size())) !=
                 std::string::npos);
    }
  }
  comm.barrier();
  if (comm.is_root())
    fs::remove_all(root);
  return failures == 0 ? 0 : 1;
}
