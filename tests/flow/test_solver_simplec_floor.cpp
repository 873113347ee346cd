// SIMPLEC's bound on A − Σ_N a_N (SolverSettings::simplec_floor): it changes the path, not the
// converged state; above α_u = 1 − floor it over-corrects p by floor/(1 − α_u), which is what
// decides whether SIMPLEC converges at high α_u (docs/flow-performance.md, fifth round).
#include "solver_fixtures.hpp"

#include <cstdio>
#include <gtest/gtest.h>

namespace vtank::flow::test {
namespace {

struct Solved {
  std::unique_ptr<IncompressibleSolver> solver;
  StepReport last;
};

Solved solve(const fv::FvMesh &fv, double au, double floor, int max_iterations) {
  SolverSettings s;
  s.algorithm = Algorithm::simplec;
  s.relax_u = au;
  s.relax_p = 1.0;
  s.simplec_floor = floor;
  s.convection = "central";
  s.reference_point = Vec3(0.05, 0.05, 0.0);
  Solved r;
  // Re 100 on the unit cavity, 24² cells.
  r.solver = std::make_unique<IncompressibleSolver>(fv, 0.01, cavity_boundaries(1.0), tight(s));
  r.solver->initialise_fluxes();
  r.last = r.solver->run_steady(1e-11, max_iterations);
  return r;
}

TEST(SolverSimplecFloor, ConvergedStateIndependentOfTheBound) {
  const auto mesh = square(1.0, 24);
  const fv::FvMesh fv(mesh);
  // 0.9: the bound is inactive in the interior; 0.97 with 0.05 (1.67× over-correction) and 0.98
  // with 0.033 (the same), where it is active in most cells.
  const Solved a = solve(fv, 0.9, 0.05, 4000);
  const Solved b = solve(fv, 0.97, 0.05, 4000);
  const Solved c = solve(fv, 0.98, 0.033, 4000);
  std::printf("iterations 0.9/0.05 %d, 0.97/0.05 %d, 0.98/0.033 %d\n", a.solver->step(),
              b.solver->step(), c.solver->step());
  for (const Solved *r : {&a, &b, &c}) {
    ASSERT_LT(r->last.residual_u, 1e-11);
    ASSERT_LT(r->last.residual_p, 1e-11);
    EXPECT_LT(r->last.continuity, 1e-10);
  }
  for (const Solved *r : {&b, &c}) {
    const double du = max_difference(a.solver->velocity(), r->solver->velocity());
    const double dp = max_difference(a.solver->pressure(), r->solver->pressure());
    std::printf("against 0.9/0.05: max |du| = %.3e, |dp| = %.3e\n", du, dp);
    EXPECT_LT(du, 1e-8);
    EXPECT_LT(dp, 1e-8);
  }
}

TEST(SolverSimplecFloor, RejectsBoundOutsideUnitInterval) {
  const auto mesh = square(1.0, 4);
  const fv::FvMesh fv(mesh);
  for (double f : {0.0, -0.1, 1.5}) {
    SolverSettings s;
    s.algorithm = Algorithm::simplec;
    s.simplec_floor = f;
    EXPECT_THROW(IncompressibleSolver(fv, 0.01, cavity_boundaries(1.0), s), InputError);
  }
}

} // namespace
} // namespace vtank::flow::test
