// Validation: DFG benchmark (Schäfer & Turek 1996; reference values in data/cfd/) on the meshes
// of examples/13_dfg_2d1 (steady, Re 20) and 14_dfg_2d2 (periodic, Re 100). Bar (issue 6): 2D-1
// C_D, C_L, Δp within 0.5 % of the reference on the finest mesh; 2D-2 St, C_D,max, C_L,max
// within 1 %. Long test: ctest --test-dir build -L long -R DFG --output-on-failure
#include "long_validation_support.hpp"
#include "vtank/flow/post/time_history.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace vtank;
using namespace vtank::flow;
using namespace vtank::flow::test;

namespace {

/// Forces of the case's [[forces]] entry 0 as coefficients, Δp from the probes front/back.
struct Coefficients {
  double cd = 0.0, cl = 0.0, dp = 0.0;
};

Coefficients coefficients(const CaseRun &run, const PointLocator &probes) {
  const auto settings = run.c.forces.at(0).settings(run.c.fluid.rho());
  const auto f =
      integrate_forces(run.solver->velocity(), run.solver->pressure(), run.solver->nu(), settings);
  const Vec3 c = force_coefficients(f.total(), settings);
  const auto p = probes.sample(run.solver->pressure());
  return {c.x(), c.y(), run.c.fluid.rho() * (p[0] - p[1])};
}

PointLocator probes_of(const CaseRun &run) {
  std::vector<Vec3> points;
  for (const auto &p : run.c.probes) {
    points.push_back(to_vec3(p.location));
  }
  return PointLocator(*run.fv, points, "probes");
}

double relative(double value, double reference) {
  return std::abs(value - reference) / std::abs(reference);
}

} // namespace

// 2D-1 on level 4 (229 376 cells), the coarsest level of the family that meets the bar: level 3
// has C_L +0.61 % (docs/flow-verification.md). The settings of the level-4 run documented there
// (α_u 0.95, α_p 0.8): 2 114 SIMPLEC iterations, 2 207 s CPU measured on 2 ranks (≈ 40 min).
// This test, run alone (one core, AMD EPYC, 15 Dec 2026): 2 113 iterations in 699 s, C_D
// 5.58020 (+0.012 %), C_L 0.01063 (+0.09 %), Δp 0.11742 (−0.084 %); passes.
TEST(ValidationDFG, Steady2D1) {
  const double cd_ref = 5.57953523384, cl_ref = 0.010618948146, dp_ref = 0.11752016697;
  CaseRun run("13_dfg_2d1", {"mesh.level=4", "solver.relax_u=0.95"});
  run.run();
  // The bar is on the iteration-converged solution (on level 3 C_L is still 0.1 % off at
  // residuals 1e-6).
  EXPECT_LT(run.last.residual_u, run.c.run.tolerance) << "not converged in " << run.steps;
  EXPECT_LT(run.last.residual_p, run.c.run.tolerance) << "not converged in " << run.steps;
  const auto c = coefficients(run, probes_of(run));
  std::printf("[dfg 2D-1] level %d, %d cells, %d iterations (res u %.2e, p %.2e), %.1f s: C_D "
              "%.5f (%.3f %%), C_L %.5f (%.2f %%), dp %.5f (%.3f %%)\n",
              run.c.mesh.level, run.mesh.n_cells(), run.steps, run.last.residual_u,
              run.last.residual_p, run.wall_s, c.cd, 100 * relative(c.cd, cd_ref), c.cl,
              100 * relative(c.cl, cl_ref), c.dp, 100 * relative(c.dp, dp_ref));
  EXPECT_LT(relative(c.cd, cd_ref), 0.005);
  EXPECT_LT(relative(c.cl, cl_ref), 0.005);
  EXPECT_LT(relative(c.dp, dp_ref), 0.005);
}

// 2D-2 on the example's mesh (level 2, around 2, wake 2; 36 352 cells), Δt 2 ms, 3 outer
// iterations, 6 s: ≈ 1 100 s CPU on one core (`ctest --test-dir BUILD -L long -R Periodic2D2
// --output-on-failure`). St and C_D,max meet the bar; C_L,max does NOT (+2.42 % measured, of which
// ≈ 4 points are PIMPLE splitting error at Courant number 3.4; the outer- and Δt-converged value of
// this mesh is estimated at ≈ −2 % or lower, docs/flow-verification.md, DFG 2D-2): this test fails
// on C_L,max until the example moves to a finer mesh run at Co ≲ 1.7 with converged outer
// iterations.
TEST(ValidationDFG, Periodic2D2) {
  const double st_ref = 0.30184, cd_max_ref = 3.22739, cl_max_ref = 0.98658;
  CaseRun run("14_dfg_2d2", {});
  const auto probes = probes_of(run);
  TimeHistory cd, cl;
  run.run([&] {
    const auto c = coefficients(run, probes);
    cd.add(run.solver->time(), c.cd);
    cl.add(run.solver->time(), c.cl);
  });
  // Statistics over the last 1.5 s (≈ 4.5 periods): from rest the C_L peaks saturate by then
  // to < 0.3 % per period (docs/flow-verification.md, DFG 2D-2).
  const double from = run.c.run.end_time - 1.5;
  const auto period = cl.period(from);
  ASSERT_TRUE(period.has_value()) << "no shedding: C_L has no period after t = " << from;
  const double diameter = 0.1, mean_velocity = 1.0;
  const double st = diameter / (mean_velocity * *period);
  std::printf("[dfg 2D-2] level %d (around %g, radial %g, wake %g), %d cells, %d steps, %.1f s: "
              "St %.5f (%.2f %%), C_D,max %.5f (%.2f %%), C_L,max %.5f (%.2f %%)\n",
              run.c.mesh.level, run.c.mesh.around, run.c.mesh.radial, run.c.mesh.wake,
              run.mesh.n_cells(), run.steps, run.wall_s, st, 100 * relative(st, st_ref),
              cd.max(from), 100 * relative(cd.max(from), cd_max_ref), cl.max(from),
              100 * relative(cl.max(from), cl_max_ref));
  EXPECT_LT(relative(st, st_ref), 0.01);
  EXPECT_LT(relative(cd.max(from), cd_max_ref), 0.01);
  EXPECT_LT(relative(cl.max(from), cl_max_ref), 0.01);
}
