// A Δt changed on restart is taken up by variable-step BDF2 (flow/restart/solver_checkpoint.hpp):
// the observed order across the step change is 2. Label slow: ≈ 0.5 s Release, ≈ 15 CPU s in the
// sanitizer build.
#include "restart_fixtures.hpp"
#include "solver_fixtures.hpp"
#include "vtank/flow/restart/solver_checkpoint.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

using namespace vtank;
using namespace vtank::flow;
namespace fs = std::filesystem;

namespace {

std::string temp_dir(const std::string &name) {
  return test::restart_temp_dir("vtank_restart_slow", name);
}

SolverSettings pimple(double dt) {
  SolverSettings s;
  s.algorithm = Algorithm::pimple;
  s.time_scheme = "bdf2";
  s.dt = dt;
  s.n_outer = 3;
  s.n_correctors = 2;
  s.relax_u = 0.8;
  s.relax_p = 0.9;
  s.convection = "linear";
  s.momentum_solver.solver = "symgs";
  s.pressure_solver.solver = "cg";
  s.pressure_solver.preconditioner = "amg";
  return test::tight(s);
}

} // namespace

TEST(Restart, ChangedTimeStepContinuesWithVariableStepBdf2) {
  // Δt to 0.2 s, a restart with Δt/2 to 0.4 s: the errors against a Δt = 1.25 ms reference fall
  // by ≈ 4 when Δt halves (second order across the step change). Wrong BDF2 coefficients after
  // the change (r = 1 instead of 1/2) make that one step's ddt O(1) wrong: first order.
  const auto mesh = mesh::channel_2d(2.0, 1.0, 16, 8, 1.0, 0.1);
  const fv::FvMesh fv(mesh);
  const auto run = [&](double dt, int steps, IncompressibleSolver *from_restart) {
    auto solver = std::make_unique<IncompressibleSolver>(
        fv, 0.02, test::impulsive_channel_boundaries(), pimple(dt));
    if (from_restart == nullptr) {
      solver->initialise_fluxes();
    } else {
      const std::string dir = temp_dir("dt_change") + "/step";
      write_solver_checkpoint(dir, *from_restart, "");
      restore_solver_checkpoint(dir, *solver);
    }
    for (int i = 0; i < steps; ++i)
      solver->advance();
    return solver;
  };
  const auto reference = run(0.00125, 320, nullptr);
  std::vector<double> errors;
  for (const double dt : {0.04, 0.02}) {
    const auto first = run(dt, static_cast<int>(std::lround(0.2 / dt)), nullptr);
    const auto second = run(0.5 * dt, static_cast<int>(std::lround(0.4 / dt)), first.get());
    EXPECT_NEAR(second->time(), 0.4, 1e-12);
    EXPECT_EQ(second->dt(), 0.5 * dt);
    errors.push_back(test::max_difference(second->velocity(), reference->velocity()));
  }
  const double order = std::log2(errors[0] / errors[1]);
  std::printf("observed order across the step change: %.2f (errors %.3e, %.3e)\n", order, errors[0],
              errors[1]);
  EXPECT_GT(order, 1.7) << "errors " << errors[0] << ", " << errors[1];
  EXPECT_LT(order, 2.5) << "errors " << errors[0] << ", " << errors[1];
}
