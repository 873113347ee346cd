// Throughput of the PISO solver on icoFoam's cavity refined to 200 × 200 (lid 1 m/s, L = 0.1 m,
// ν = 0.01 m²/s, Δt = 2.5e-4 s, 2 correctors, p: CG + BoomerAMG 1e-6, U: BiCGStab + ILU 1e-5),
// the case of bench/flow/flow_vs_openfoam.sh "ico". Prints wall and CPU ms per step; asserts only
// physics (mass conservation, Courant number). Label long: ctest -L long -R CavityTiming
//   OMP_NUM_THREADS=1 build/tests/flow/flow_longs --gtest_filter=*CavityTiming*
#include "solver_fixtures.hpp"

#include <chrono>
#include <cstdio>
#include <ctime>
#include <gtest/gtest.h>

namespace vtank::flow::test {
namespace {

TEST(SolverCavityTiming, Piso200) {
  const Index n = 200;
  const auto mesh = mesh::box_mesh(Vec3::Zero(), Vec3(0.1, 0.1, 0.01), {n, n, 1},
                                   mesh::CellKind::hexahedra, {1.0, 1.0, 1.0}, true);
  const fv::FvMesh fv(mesh);
  SolverSettings s;
  s.algorithm = Algorithm::piso;
  s.time_scheme = "euler";
  s.dt = 2.5e-4;
  s.n_correctors = 2;
  s.convection = "linear";
  s.gradient = "gauss_linear";
  s.pressure_solver.tolerance = 1e-6;
  s.pressure_solver.rel_tol = 0.0;
  s.momentum_solver.tolerance = 1e-5;
  s.momentum_solver.rel_tol = 0.0;
  for (const bool reuse : {false, true}) {
    s.pressure_solver.reuse_preconditioner = reuse ? 1000000 : 0; // never rebuilt / always
    IncompressibleSolver solver(fv, 0.01, cavity_boundaries(1.0), s);
    solver.initialise_fluxes();
    for (int i = 0; i < 3; ++i)
      solver.advance();
    const int steps = 20;
    int itp = 0, itu = 0;
    StepReport r;
    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    for (int i = 0; i < steps; ++i) {
      r = solver.advance();
      itp += r.linear_iterations_p;
      itu += r.linear_iterations_u;
    }
    const double cpu = 1e3 * static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC / steps;
    const double wall =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count() /
        steps;
    std::printf("cavity 200x200 PISO (reuse AMG %d): %.1f ms/step wall, %.1f ms/step CPU, "
                "p/U iterations per step %.1f/%.1f, Co %.3f, continuity %.1e\n",
                reuse ? 1 : 0, wall, cpu, static_cast<double>(itp) / steps,
                static_cast<double>(itu) / steps, r.max_courant, r.continuity);
    EXPECT_LT(r.continuity, 1e-5); // linear tolerance 1e-6 on the pressure
    EXPECT_NEAR(r.max_courant, 0.5, 0.05);
  }
}

} // namespace
} // namespace vtank::flow::test
