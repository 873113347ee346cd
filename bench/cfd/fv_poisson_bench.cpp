// Assembly + PETSc solve of a pressure-type Laplace problem on an n³ box (default 100³ = 1 M
// cells): ∇²T = 0, T = 0 on xmin and ymin, T = 1 on xmax and ymax, zero gradient on zmin/zmax,
// initial guess 0, normalised residual 1e-6 (OpenFOAM's definition), relTol 0. The same case
// runs in OpenFOAM's laplacianFoam (bench/cfd/poisson_vs_openfoam.sh).
//   fv_poisson_bench [n] [solver+preconditioner ...]   e.g. fv_poisson_bench 100 cg+boomeramg
#include "vtank/fv/fvm.hpp"
#include "vtank/linalg/linear_solver.hpp"
#include "vtank/mesh/block_mesh.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

using namespace vtank;
using Clock = std::chrono::steady_clock;

namespace {
double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}
} // namespace

int main(int argc, char **argv) {
  const Index n = argc > 1 ? static_cast<Index>(std::atoi(argv[1])) : 100;
  std::vector<std::string> methods;
  for (int i = 2; i < argc; ++i)
    methods.emplace_back(argv[i]);
  if (methods.empty())
    methods = {"cg+boomeramg", "cg+gamg"};
  auto t0 = Clock::now();
  const auto m = mesh::box_mesh(Vec3::Zero(), Vec3::Ones(), {n, n, n});
  std::printf("mesh: %d cells, %d faces, generated in %.2f s\n", m.n_cells(), m.n_faces(),
              since(t0));
  t0 = Clock::now();
  fv::FvMesh fvm(m);
  fv::ScalarField t(fvm, "T", 0.0);
  for (const char *p : {"xmin", "ymin"})
    t.set_condition(p, std::make_unique<fv::FixedValue<double>>(0.0));
  for (const char *p : {"xmax", "ymax"})
    t.set_condition(p, std::make_unique<fv::FixedValue<double>>(1.0));
  for (const char *p : {"zmin", "zmax"})
    t.set_condition(p, std::make_unique<fv::ZeroGradient<double>>());
  t.correct_boundary_conditions(0.0);
  (void)fvm.pattern();
  std::printf("fv setup (geometry, pattern): %.2f s\n", since(t0));
  for (const auto &method : methods) {
    const auto plus = method.find('+');
    linalg::SolverOptions o;
    o.solver = method.substr(0, plus);
    o.preconditioner = plus == std::string::npos ? "none" : method.substr(plus + 1);
    o.tolerance = 1e-6;
    o.rel_tol = 0.0;
    o.max_iter = 5000;
    linalg::LinearSolver solver(o);
    for (int repeat = 0; repeat < 2; ++repeat) {
      std::fill(t.values().begin(), t.values().end(), 0.0);
      t.correct_boundary_conditions(0.0);
      t0 = Clock::now();
      auto eqn = fvm::laplacian(1.0, t);
      const double assembly = since(t0);
      t0 = Clock::now();
      const auto rep = eqn.solve(solver).front();
      const double total = since(t0);
      std::printf("vtank %s: cells %d assembly_s %.3f solve_total_s %.3f (setup %.3f, krylov %.3f) "
                  "iterations %d initial %.3e final %.3e%s\n",
                  rep.method.c_str(), m.n_cells(), assembly, total, rep.setup_seconds,
                  rep.solve_seconds, rep.iterations, rep.initial_residual, rep.final_residual,
                  rep.converged ? "" : " NOT CONVERGED");
    }
  }
  return 0;
}
