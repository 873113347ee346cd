// Steady SIMPLE / SIMPLEC reach OpenFOAM-normalised initial residuals of 1e-5 (u and p) within a
// stated number of iterations at OpenFOAM-like factors: SIMPLEC with α_u = 0.9, α_p = 1 (as
// simpleFoam's "consistent yes" tutorials) and SIMPLE with 0.7 / 0.3. Closed domain (lid-driven
// cavity, pressure reference cell) and open domain (developing channel flow, velocity inlet,
// pressure outlet). The iteration bounds are about 1.3× the measured counts (96 / 304 cavity,
// 128 / 75 channel, printed), so a residual that levels off, or a convergence rate that drops,
// fails the test.
#include "solver_fixtures.hpp"

#include <cstdio>
#include <gtest/gtest.h>

namespace vtank::flow::test {
namespace {

struct Run {
  int iterations;
  StepReport last;
};

SolverSettings factors(Algorithm a) {
  SolverSettings s;
  s.algorithm = a;
  s.convection = "linear_upwind";
  s.relax_u = a == Algorithm::simplec ? 0.9 : 0.7;
  s.relax_p = a == Algorithm::simplec ? 1.0 : 0.3;
  // simpleFoam-like stopping of the linear solves: one decade per solve, absolute floors.
  s.pressure_solver.rel_tol = 0.1;
  s.momentum_solver.rel_tol = 0.1;
  s.momentum_solver.tolerance = 1e-6;
  return s;
}

Run solve(const fv::FvMesh &fv, double nu, const std::vector<FlowBoundary> &b, SolverSettings s,
          int max_iterations) {
  IncompressibleSolver solver(fv, nu, b, s);
  solver.initialise_fluxes();
  const auto r = solver.run_steady(1e-5, max_iterations);
  return {solver.step(), r};
}

/// Lid-driven cavity Re 100 (L = 1 m, lid 1 m/s, ν = 0.01 m²/s) on 32² cells.
Run cavity(Algorithm a, int max_iterations) {
  const auto mesh = square(1.0, 32);
  const fv::FvMesh fv(mesh);
  auto s = factors(a);
  s.reference_point = Vec3(0.5, 0.5, 0.05);
  return solve(fv, 0.01, cavity_boundaries(1.0), s, max_iterations);
}

/// Developing flow in a 4 × 1 channel (32 × 8 cells), uniform inlet 1 m/s, Re 100 on the height.
Run channel(Algorithm a, int max_iterations) {
  const auto mesh = mesh::channel_2d(4.0, 1.0, 32, 8, 1.0, 0.1);
  const fv::FvMesh fv(mesh);
  FlowBoundary inlet{"inlet", FlowBoundaryType::velocity_inlet};
  inlet.velocity = fv::PatchValue<Vec3>(Vec3(1.0, 0.0, 0.0));
  std::vector<FlowBoundary> b{inlet,
                              {"outlet", FlowBoundaryType::pressure_outlet},
                              {"bottomWall", FlowBoundaryType::no_slip_wall},
                              {"topWall", FlowBoundaryType::no_slip_wall}};
  return solve(fv, 0.01, b, factors(a), max_iterations);
}

void expect_converged(const char *what, const Run &r, int bound) {
  std::printf("%s: %d iterations, residuals u %.2e p %.2e, continuity %.1e\n", what, r.iterations,
              r.last.residual_u, r.last.residual_p, r.last.continuity);
  EXPECT_LT(r.last.residual_u, 1e-5) << what;
  EXPECT_LT(r.last.residual_p, 1e-5) << what;
  EXPECT_LE(r.iterations, bound) << what;
}

TEST(SolverSteadyConvergence, CavitySimplecAndSimpleReachTheTolerance) {
  expect_converged("cavity SIMPLEC 0.9/1.0", cavity(Algorithm::simplec, 1000), 125);
  expect_converged("cavity SIMPLE 0.7/0.3", cavity(Algorithm::simple, 1000), 400);
}

TEST(SolverSteadyConvergence, ChannelSimplecAndSimpleReachTheTolerance) {
  expect_converged("channel SIMPLEC 0.9/1.0", channel(Algorithm::simplec, 1000), 170);
  expect_converged("channel SIMPLE 0.7/0.3", channel(Algorithm::simple, 1000), 100);
}

} // namespace
} // namespace vtank::flow::test
