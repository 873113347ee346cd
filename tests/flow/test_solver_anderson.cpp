// Anderson acceleration of the steady SIMPLE(C) iteration (SolverSettings::anderson_depth,
// steady_acceleration.cpp): it changes the path, not the converged state, and takes fewer
// iterations than plain SIMPLEC on the Re 100 cavity (closed domain, pressure reference) and on
// a developing channel flow (velocity inlet, pressure outlet: mixed outlet fluxes stay
// consistent); bad settings are InputErrors naming the key.
#include "solver_fixtures.hpp"
#include "vtank/core/error.hpp"

#include <cstdio>
#include <gtest/gtest.h>

namespace vtank::flow::test {
namespace {

struct Solved {
  std::unique_ptr<IncompressibleSolver> solver;
  StepReport last;
};

SolverSettings cavity_settings(int depth) {
  SolverSettings s;
  s.algorithm = Algorithm::simplec;
  s.relax_u = 0.98;
  s.relax_p = 1.0;
  s.simplec_floor = 0.033;
  s.convection = "central";
  s.reference_point = Vec3(0.05, 0.05, 0.0);
  s.anderson_depth = depth;
  return tight(s);
}

SolverSettings channel_settings(int depth) {
  SolverSettings s;
  s.algorithm = Algorithm::simple;
  s.relax_u = 0.7;
  s.relax_p = 0.3;
  s.convection = "linear_upwind";
  s.anderson_depth = depth;
  return tight(s);
}

std::vector<FlowBoundary> developing_channel() {
  FlowBoundary inlet{"inlet", FlowBoundaryType::velocity_inlet};
  inlet.velocity = fv::PatchValue<Vec3>(Vec3(1.0, 0.0, 0.0)); // uniform: the flow develops
  return {inlet,
          {"outlet", FlowBoundaryType::pressure_outlet},
          {"bottomWall", FlowBoundaryType::no_slip_wall},
          {"topWall", FlowBoundaryType::no_slip_wall}};
}

Solved solve(const fv::FvMesh &fv, double nu, std::vector<FlowBoundary> b, SolverSettings s) {
  Solved r;
  r.solver = std::make_unique<IncompressibleSolver>(fv, nu, std::move(b), std::move(s));
  r.solver->initialise_fluxes();
  r.last = r.solver->run_steady(1e-11, 5000);
  return r;
}

void expect_same_state(const Solved &plain, const Solved &fast, const char *what) {
  for (const Solved *r : {&plain, &fast}) {
    ASSERT_LT(r->last.residual_u, 1e-11) << what;
    ASSERT_LT(r->last.residual_p, 1e-11) << what;
    EXPECT_LT(r->last.continuity, 1e-10) << what;
  }
  const double du = max_difference(plain.solver->velocity(), fast.solver->velocity());
  const double dp = max_difference(plain.solver->pressure(), fast.solver->pressure());
  std::printf("%s: plain %d iterations, accelerated %d; max |du| = %.3e, |dp| = %.3e\n", what,
              plain.solver->step(), fast.solver->step(), du, dp);
  EXPECT_LT(du, 1e-8) << what;
  EXPECT_LT(dp, 1e-8) << what;
}

TEST(SolverAnderson, CavitySameStateInFewerIterations) {
  const auto mesh = square(1.0, 24);
  const fv::FvMesh fv(mesh);
  const Solved plain = solve(fv, 0.01, cavity_boundaries(1.0), cavity_settings(0));
  for (int depth : {2, 3}) {
    const Solved fast = solve(fv, 0.01, cavity_boundaries(1.0), cavity_settings(depth));
    expect_same_state(plain, fast, depth == 2 ? "cavity Re 100, depth 2" : "cavity, depth 3");
    EXPECT_LT(fast.solver->step(), (2 * plain.solver->step()) / 3) << "depth " << depth;
  }
}

TEST(SolverAnderson, DevelopingChannelWithOutletSameStateInFewerIterations) {
  const auto mesh = mesh::channel_2d(4.0, 1.0, 32, 8, 1.0, 0.1);
  const fv::FvMesh fv(mesh);
  const Solved plain = solve(fv, 0.01, developing_channel(), channel_settings(0));
  const Solved fast = solve(fv, 0.01, developing_channel(), channel_settings(3));
  expect_same_state(plain, fast, "developing channel Re 100, SIMPLE 0.7/0.3, depth 3");
  EXPECT_LT(fast.solver->step(), (4 * plain.solver->step()) / 5);
}

TEST(SolverAnderson, StartIterationIsHonoured) {
  // Before anderson_start the iterations are plain SIMPLEC, identical bit for bit; the first
  // accelerated one has no history yet (x + (G(x) − x)), the second uses one column.
  const auto mesh = square(1.0, 8);
  const fv::FvMesh fv(mesh);
  SolverSettings late = cavity_settings(2);
  late.anderson_start = 6;
  IncompressibleSolver a(fv, 0.01, cavity_boundaries(1.0), cavity_settings(0));
  IncompressibleSolver b(fv, 0.01, cavity_boundaries(1.0), late);
  a.initialise_fluxes();
  b.initialise_fluxes();
  for (int k = 1; k <= 7; ++k) {
    a.advance();
    b.advance();
    const double du = max_difference(a.velocity(), b.velocity());
    if (k < 6) {
      EXPECT_EQ(du, 0.0) << "iteration " << k;
    }
    if (k == 7) {
      EXPECT_GT(du, 1e-8) << "iteration 7 mixes with one column";
    }
  }
}

TEST(SolverAnderson, BadSettingsAreInputErrors) {
  const auto mesh = square(1.0, 4);
  const fv::FvMesh fv(mesh);
  const auto expect_error = [&](SolverSettings s, const std::string &key) {
    try {
      IncompressibleSolver solver(fv, 0.01, cavity_boundaries(1.0), s);
      ADD_FAILURE() << "no error for " << key;
    } catch (const InputError &e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  };
  SolverSettings s = cavity_settings(-1);
  expect_error(s, "anderson_depth");
  s = cavity_settings(2);
  s.anderson_damping = 0.0;
  expect_error(s, "anderson_damping");
  s.anderson_damping = 1.5;
  expect_error(s, "anderson_damping");
  s = cavity_settings(2);
  s.anderson_start = 0;
  expect_error(s, "anderson_start");
}

} // namespace
} // namespace vtank::flow::test
