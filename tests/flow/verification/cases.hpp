#pragma once
// The two verification problems set up on the flow solver's public API (the contract
// src/flow/incompressible_solver.hpp): steady Kovasznay flow and the decaying Taylor–Green vortex,
// both with the exact velocity imposed on every side (velocity_inlet with u(x, t)) and the pressure
// level fixed by the solver's reference cell (closed domain).
#include "analytic.hpp"
#include "meshes.hpp"
#include "norms.hpp"

#include "vtank/flow/incompressible_solver.hpp"

#include <chrono>
#include <cmath>
#include <string>
#include <vector>

namespace vtank::flow::verification {

/// One mesh level of a verification sequence.
struct Level {
  MeshKind kind = MeshKind::cartesian;
  Index n = 0;              ///< refinement parameter (cells along the reference length)
  double h = 0.0;           ///< nominal spacing [m]
  Index cells = 0;          ///< cells of the mesh
  double dt = 0.0;          ///< time step (transient) [s]
  Errors error;             ///< against the exact solution
  int iterations = 0;       ///< SIMPLE iterations or time steps
  int outer_iterations = 0; ///< transient: total outer iterations over all steps
  bool converged = false;   ///< steady: the residuals reached the tolerance
  double seconds = 0.0;     ///< wall time of the solve
  StepReport last;          ///< report of the last iteration / step
  std::vector<Vec3> u;      ///< final velocity (owned cells)
  std::vector<double> p;    ///< final pressure (owned cells)
};

/// Exact velocity on every in-plane side: u(x, t) as a velocity_inlet.
inline std::vector<FlowBoundary> dirichlet_sides(const fv::PatchValue<Vec3>::Function &velocity) {
  std::vector<FlowBoundary> out;
  for (const auto &name : side_patches()) {
    FlowBoundary b;
    b.patch = name;
    b.type = FlowBoundaryType::velocity_inlet;
    b.velocity = fv::PatchValue<Vec3>(velocity);
    out.push_back(std::move(b));
  }
  return out;
}

/// Tight linear solves so that the measured errors are discretisation errors only.
inline void tight_linear_solvers(SolverSettings &s, double tolerance) {
  s.momentum_solver.tolerance = tolerance;
  s.momentum_solver.rel_tol = 0.0;
  s.pressure_solver.tolerance = tolerance;
  s.pressure_solver.rel_tol = 0.0;
}

// ---------------------------------------------------------------------------------------------
// Kovasznay flow on [−0.5, 1] × [−0.5, 1.5] (two periods in y, so the discrete boundary fluxes of
// the exact solution balance exactly on any mesh with the side points fixed): 3m × 4m cells,
// h = 0.5/m.

struct KovasznayRun {
  MeshKind kind = MeshKind::cartesian;
  Index m = 4;
  double reynolds = 40.0;
  Algorithm algorithm = Algorithm::simple;
  double relax_u = 0.7, relax_p = 0.3; ///< the thesis' values (spec, Table 2.3)
  std::string convection = "linear_upwind";
  std::string gradient = SolverSettings{}.gradient; ///< fv gradient scheme (solver default)
  double tolerance = 1e-8;                          ///< residual_u and residual_p of run_steady
  int max_iterations = 5000;
  /// Linear solves per iteration: to `linear_tolerance` or a tenth (momentum) / a twentieth
  /// (pressure) of the initial residual, so that the initial residuals can fall below `tolerance`.
  double linear_tolerance = 1e-11;
};

inline Level solve_kovasznay(const KovasznayRun &run) {
  const Kovasznay exact{run.reynolds};
  const auto m =
      rectangle_mesh(run.kind, Vec3(-0.5, -0.5, 0.0), Vec3(1.0, 1.5, 0.0), 3 * run.m, 4 * run.m);
  const fv::FvMesh fv(m);
  SolverSettings s;
  s.algorithm = run.algorithm;
  s.relax_u = run.relax_u;
  s.relax_p = run.relax_p;
  s.convection = run.convection;
  s.gradient = run.gradient;
  s.momentum_solver.tolerance = run.linear_tolerance;
  s.momentum_solver.rel_tol = 0.1;
  s.pressure_solver.tolerance = run.linear_tolerance;
  s.pressure_solver.rel_tol = 0.05;
  s.reference_point = Vec3(0.25, 0.5, 0.05);
  s.reference_pressure = exact.pressure(s.reference_point);
  IncompressibleSolver solver(
      fv, exact.nu(), dirichlet_sides([exact](const Vec3 &x, double) { return exact.velocity(x); }),
      s);
  for (Index c = 0; c < m.n_cells(); ++c) // free stream as the initial guess
    solver.velocity()[c] = Vec3(1.0, 0.0, 0.0);
  solver.initialise_fluxes();
  const auto t0 = std::chrono::steady_clock::now();
  Level out;
  out.last = solver.run_steady(run.tolerance, run.max_iterations);
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.kind = run.kind;
  out.n = run.m;
  out.h = 0.5 / static_cast<double>(run.m);
  out.cells = m.n_cells();
  out.iterations = solver.step();
  out.converged = out.last.residual_u < run.tolerance && out.last.residual_p < run.tolerance;
  out.u.assign(solver.velocity().values().begin(),
               solver.velocity().values().begin() + m.n_cells());
  out.p.assign(solver.pressure().values().begin(),
               solver.pressure().values().begin() + m.n_cells());
  out.error = errors(
      fv, out.u, out.p, [&](const Vec3 &x) { return exact.velocity(x); },
      [&](const Vec3 &x) { return exact.pressure(x); });
  return out;
}

/// Kovasznay flow marched in time with PIMPLE (converged outer iterations) from the exact field to
/// t_end: with steady boundary values the state tends to the steady discrete solution, which must
/// be the SIMPLE one whatever Δt (consistent Rhie–Chow).
inline Level march_kovasznay(MeshKind kind, Index m_level, const std::string &time_scheme,
                             double dt, double t_end) {
  const Kovasznay exact{40.0};
  const auto m =
      rectangle_mesh(kind, Vec3(-0.5, -0.5, 0.0), Vec3(1.0, 1.5, 0.0), 3 * m_level, 4 * m_level);
  const fv::FvMesh fv(m);
  SolverSettings s;
  s.algorithm = Algorithm::pimple;
  s.time_scheme = time_scheme;
  s.dt = dt;
  s.n_outer = 100;
  s.outer_tolerance = 1e-8;
  s.relax_u = 1.0;
  s.relax_p = 1.0;
  tight_linear_solvers(s, 1e-12);
  s.reference_point = Vec3(0.25, 0.5, 0.05);
  s.reference_pressure = exact.pressure(s.reference_point);
  IncompressibleSolver solver(
      fv, exact.nu(), dirichlet_sides([exact](const Vec3 &x, double) { return exact.velocity(x); }),
      s);
  for (Index c = 0; c < m.n_cells(); ++c) {
    solver.velocity()[c] = exact.velocity(m.cell_centre(c));
    solver.pressure()[c] = exact.pressure(m.cell_centre(c));
  }
  solver.initialise_fluxes();
  const auto n_steps = static_cast<int>(std::lround(t_end / dt));
  Level out;
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < n_steps; ++i) {
    out.last = solver.advance();
    out.outer_iterations += out.last.outer_iterations;
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.kind = kind;
  out.n = m_level;
  out.h = 0.5 / static_cast<double>(m_level);
  out.dt = dt;
  out.cells = m.n_cells();
  out.iterations = n_steps;
  out.converged = true;
  out.u.assign(solver.velocity().values().begin(),
               solver.velocity().values().begin() + m.n_cells());
  out.p.assign(solver.pressure().values().begin(),
               solver.pressure().values().begin() + m.n_cells());
  out.error = errors(
      fv, out.u, out.p, [&](const Vec3 &x) { return exact.velocity(x); },
      [&](const Vec3 &x) { return exact.pressure(x); });
  return out;
}

// ---------------------------------------------------------------------------------------------
// Taylor–Green vortex on [0, 1]² (k = 2π), exact initial u and p, exact time-dependent velocity on
// the sides; n × n cells, h = 1/n.

struct TaylorGreenRun {
  MeshKind kind = MeshKind::cartesian;
  Index n = 16;
  double nu = 0.01;
  Algorithm algorithm = Algorithm::pimple;
  std::string time_scheme = "bdf2";
  double dt = 0.01, t_end = 0.2;
  int n_outer = 100; ///< PIMPLE: outer iterations to convergence
  double outer_tolerance = 1e-8;
  int n_correctors = 2;
  /// Non-final outer iterations (PIMPLE; converged, so the result does not depend on them). The
  /// unrelaxed outer iterations diverge on the 64² wavy mesh (solver-bugs.md V8): 0.8/0.5 there.
  double relax_u = 1.0, relax_p = 1.0;
  double linear_tolerance = 1e-12;
};

inline mesh::PolyMesh taylor_green_mesh(MeshKind kind, Index n) {
  return rectangle_mesh(kind, Vec3(0.0, 0.0, 0.0), Vec3(1.0, 1.0, 0.0), n, n);
}

inline Level solve_taylor_green(const TaylorGreenRun &run) {
  const TaylorGreen exact{run.nu};
  const auto m = taylor_green_mesh(run.kind, run.n);
  const fv::FvMesh fv(m);
  SolverSettings s;
  s.algorithm = run.algorithm;
  s.time_scheme = run.time_scheme;
  s.dt = run.dt;
  s.n_outer = run.algorithm == Algorithm::piso ? 1 : run.n_outer;
  s.outer_tolerance = run.outer_tolerance;
  s.n_correctors = run.n_correctors;
  s.relax_u = run.relax_u; // converged outer iterations: the result must not depend on these
  s.relax_p = run.relax_p;
  tight_linear_solvers(s, run.linear_tolerance);
  s.reference_point = Vec3(0.5, 0.5, 0.05);
  IncompressibleSolver solver(
      fv, run.nu,
      dirichlet_sides([exact](const Vec3 &x, double t) { return exact.velocity(x, t); }), s);
  for (Index c = 0; c < m.n_cells(); ++c) {
    solver.velocity()[c] = exact.velocity(m.cell_centre(c), 0.0);
    solver.pressure()[c] = exact.pressure(m.cell_centre(c), 0.0);
  }
  solver.initialise_fluxes();
  const auto n_steps = static_cast<int>(std::lround(run.t_end / run.dt));
  Level out;
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < n_steps; ++i) {
    out.last = solver.advance();
    out.outer_iterations += out.last.outer_iterations;
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.kind = run.kind;
  out.n = run.n;
  out.h = 1.0 / static_cast<double>(run.n);
  out.dt = run.dt;
  out.cells = m.n_cells();
  out.iterations = n_steps;
  out.converged = true;
  out.u.assign(solver.velocity().values().begin(),
               solver.velocity().values().begin() + m.n_cells());
  out.p.assign(solver.pressure().values().begin(),
               solver.pressure().values().begin() + m.n_cells());
  const double t = solver.time();
  out.error = errors(
      fv, out.u, out.p, [&](const Vec3 &x) { return exact.velocity(x, t); },
      [&](const Vec3 &x) { return exact.pressure(x, t); });
  return out;
}

} // namespace vtank::flow::verification
