// vtank's own aggregation AMG (preconditioner = "amg" with cg, solver = "amg"): CG+AMG
// iterations nearly independent of h on 2-D and 3-D Poisson, the same solution as CG+BoomerAMG
// and LU, aggregates of ~5 (2-D) / ~10 (3-D) cells, singular closed-domain (Neumann) matrices,
// rejection of non-symmetric matrices, aggregate reuse, and no PETSc initialisation.
#include "poisson_grid.hpp"
#include "vtank/core/error.hpp"
#include "vtank/linalg/amg.hpp"
#include "vtank/linalg/amg_solver.hpp"
#include "vtank/linalg/linear_solver.hpp"
#include "vtank/linalg/petsc_session.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>

namespace vtank::linalg {
namespace {

/// Poisson on an nx×ny×nz grid with Dirichlet walls (neumann = false) or a closed box.
/// Face coefficients vary 1:10 in space (stretched-cell-like contrast).
struct Poisson {
  int nx, ny, nz;
  test::GridFaces g;
  std::shared_ptr<const CsrPattern> p;
  CsrMatrix a;
  std::vector<double> b;
  Poisson(int nx_, int ny_, int nz_, bool neumann = false)
      : nx(nx_), ny(ny_), nz(nz_), g(test::grid_faces(nx, ny, nz)),
        p(std::make_shared<CsrPattern>(g.n_cells, g.owner, g.neighbour)), a(p) {
    a.set_zero();
    for (std::size_t f = 0; f < g.owner.size(); ++f) {
      const double c = 1.0 + 9.0 * std::pow(std::sin(0.01 * static_cast<double>(f)), 2);
      a.add_face(static_cast<Index>(f), -c, -c);
      a.add_diag(g.owner[f], c);
      a.add_diag(g.neighbour[f], c);
    }
    b.resize(static_cast<std::size_t>(g.n_cells));
    double mean = 0.0;
    for (Index i = 0; i < g.n_cells; ++i) {
      const auto iu = static_cast<std::size_t>(i);
      if (!neumann && i % nx == 0)
        a.add_diag(i, 2.0); // fixed-value wall at x = 0
      b[iu] = std::sin(0.001 * i) + 0.1 * std::cos(0.37 * i);
      mean += b[iu];
    }
    if (neumann) { // consistent right side: zero mean
      mean /= static_cast<double>(b.size());
      for (auto &v : b)
        v -= mean;
    }
  }
};

SolverOptions options(const std::string &solver, const std::string &pc, double tol) {
  SolverOptions o;
  o.solver = solver;
  o.preconditioner = pc;
  o.tolerance = tol;
  o.max_iter = 500;
  return o;
}

double max_diff(const std::vector<double> &x, const std::vector<double> &y, bool minus_mean) {
  double mx = 0.0, my = 0.0;
  if (minus_mean) {
    for (std::size_t i = 0; i < x.size(); ++i)
      mx += x[i], my += y[i];
    mx /= static_cast<double>(x.size());
    my /= static_cast<double>(x.size());
  }
  double d = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i)
    d = std::max(d, std::abs((x[i] - mx) - (y[i] - my)));
  return d;
}

double max_abs(const std::vector<double> &x) {
  double m = 0.0;
  for (double v : x)
    m = std::max(m, std::abs(v));
  return m;
}

int amg_iterations(int n, int dim) {
  Poisson s(n, n, dim == 3 ? n : 1);
  LinearSolver solver(options("cg", "amg", 1e-10));
  std::vector<double> x(s.b.size(), 0.0);
  const auto rep = solver.solve(s.a, s.b, x, "p");
  EXPECT_TRUE(rep.converged) << rep.summary();
  std::printf("%d-D %d^%d: %d CG+AMG iterations\n", dim, n, dim, rep.iterations);
  return rep.iterations;
}

TEST(Amg, IterationsNearlyIndependentOfMeshSize2D) {
  // 32², 64², 128²: unsmoothed aggregation + symmetric GS cycle; iterations grow at most
  // 1.4x over a 16x increase of unknowns (CG alone: ~4x), and stay below 35 (measured 27, 31,
  // 30; 3-D 12³, 24³, 40³: 23, 28, 28).
  const int i1 = amg_iterations(32, 2), i2 = amg_iterations(64, 2), i3 = amg_iterations(128, 2);
  EXPECT_LE(i3, 35);
  EXPECT_LE(static_cast<double>(i3), 1.4 * i1) << i1 << " " << i2 << " " << i3;
  EXPECT_LE(i2, i3 + 2);
}

TEST(Amg, IterationsNearlyIndependentOfMeshSize3D) {
  const int i1 = amg_iterations(12, 3), i2 = amg_iterations(24, 3), i3 = amg_iterations(40, 3);
  EXPECT_LE(i3, 35);
  EXPECT_LE(static_cast<double>(i3), 1.4 * i1) << i1 << " " << i2 << " " << i3;
}

TEST(Amg, AggregatesOfAboutFiveIn2DAndTenIn3D) {
  Poisson s2(64, 64, 1), s3(24, 24, 24);
  AmgHierarchy h2, h3;
  h2.build(s2.a);
  h3.build(s3.a);
  ASSERT_GE(h2.n_levels(), 3);
  ASSERT_GE(h3.n_levels(), 2);
  const double r2 = static_cast<double>(h2.global_rows(0)) / static_cast<double>(h2.global_rows(1));
  const double r3 = static_cast<double>(h3.global_rows(0)) / static_cast<double>(h3.global_rows(1));
  // Two passes of groups of 2-3 in 2-D, three in 3-D.
  EXPECT_GT(r2, 3.5);
  EXPECT_LT(r2, 6.0);
  EXPECT_GT(r3, 7.0);
  EXPECT_LT(r3, 12.0);
  EXPECT_LE(h2.global_rows(h2.n_levels() - 1), 150);
  EXPECT_LT(h3.operator_complexity(), 1.6);
}

TEST(Amg, SolutionEqualsBoomerAmgAndLu) {
  Poisson s(20, 18, 16);
  std::vector<double> x_amg(s.b.size(), 0.0), x_hypre(x_amg), x_lu(x_amg);
  LinearSolver amg(options("cg", "amg", 1e-12));
  LinearSolver hypre(options("cg", "boomeramg", 1e-12));
  LinearSolver lu(options("direct", "none", 1e-12));
  EXPECT_TRUE(amg.solve(s.a, s.b, x_amg, "p").converged);
  EXPECT_TRUE(hypre.solve(s.a, s.b, x_hypre, "p").converged);
  lu.solve(s.a, s.b, x_lu, "p");
  const double scale = max_abs(x_lu);
  EXPECT_LT(max_diff(x_amg, x_lu, false), 1e-9 * scale);
  EXPECT_LT(max_diff(x_amg, x_hypre, false), 1e-9 * scale);
}

/// The cycle (fused residual sweeps, W-cycle, coarse correction) is a symmetric positive
/// definite operator, as CG needs: <M⁻¹u, v> = <u, M⁻¹v> to rounding and <M⁻¹u, u> > 0, on a
/// 2-D (W below level 0) and a 3-D (W from level 0) matrix with at least 3 levels.
TEST(Amg, CycleIsASymmetricPositiveDefiniteOperator) {
  for (const auto &dims : {std::array<int, 3>{64, 64, 1}, std::array<int, 3>{24, 24, 24}}) {
    Poisson sys(dims[0], dims[1], dims[2]);
    AmgHierarchy h;
    h.build(sys.a);
    ASSERT_GE(h.n_levels(), 3);
    const auto n = sys.b.size();
    std::vector<double> u(n), v(n), mu(n), mv(n);
    for (std::size_t i = 0; i < n; ++i) {
      u[i] = std::sin(0.7 * static_cast<double>(i)) + 0.2;
      v[i] = std::cos(0.31 * static_cast<double>(i * i % 977));
    }
    h.apply(u, mu);
    h.apply(v, mv);
    double muv = 0.0, umv = 0.0, muu = 0.0, scale = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      muv += mu[i] * v[i];
      umv += u[i] * mv[i];
      muu += mu[i] * u[i];
      scale += std::abs(mu[i] * v[i]) + std::abs(u[i] * mv[i]);
    }
    std::printf("%dx%dx%d: <Mu,v> = %.15e, <u,Mv> = %.15e, <Mu,u> = %.3e\n", dims[0], dims[1],
                dims[2], muv, umv, muu);
    EXPECT_LT(std::abs(muv - umv), 1e-12 * scale);
    EXPECT_GT(muu, 0.0);
  }
}

TEST(Amg, StandaloneCyclesConverge) {
  Poisson s(40, 40, 1);
  std::vector<double> x(s.b.size(), 0.0), x_lu(x);
  LinearSolver amg(options("amg", "none", 1e-10));
  const auto rep = amg.solve(s.a, s.b, x, "p");
  EXPECT_TRUE(rep.converged) << rep.summary();
  EXPECT_EQ(rep.method, "amg");
  EXPECT_LT(rep.iterations, 200);
  LinearSolver(options("direct", "none", 1e-12)).solve(s.a, s.b, x_lu, "p");
  EXPECT_LT(max_diff(x, x_lu, false), 1e-7 * max_abs(x_lu));
}

TEST(Amg, SingularClosedDomainConvergesToTheSolutionUpToAConstant) {
  // Pure Neumann: A 1 = 0, the coarsest LDL^T meets a zero pivot and skips it.
  Poisson s(24, 20, 10, true);
  std::vector<double> x(s.b.size(), 0.0), x_cg(x);
  LinearSolver amg(options("cg", "amg", 1e-10));
  const auto rep = amg.solve(s.a, s.b, x, "p");
  EXPECT_TRUE(rep.converged) << rep.summary();
  EXPECT_LT(rep.iterations, 40);
  std::vector<double> ax(x.size());
  s.a.multiply(x, ax);
  double r = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i)
    r = std::max(r, std::abs(s.b[i] - ax[i]));
  EXPECT_LT(r, 1e-8 * max_abs(s.b));
  // The same solution up to the constant as plain CG (no preconditioner, also valid here).
  LinearSolver cg(options("cg", "none", 1e-11));
  cg.solve(s.a, s.b, x_cg, "p");
  EXPECT_LT(max_diff(x, x_cg, true), 1e-7 * max_abs(x_cg));
}

TEST(Amg, NonSymmetricMatrixIsRejected) {
  Poisson s(10, 10, 4);
  s.a.add_face(3, 0.0, -0.5); // a(n, o) only: upwind-like, no longer symmetric
  std::vector<double> x(s.b.size(), 0.0);
  LinearSolver amg(options("cg", "amg", 1e-8));
  EXPECT_THROW(amg.solve(s.a, s.b, x, "p"), RunError);
  EXPECT_THROW(options("bicgstab", "amg", 1e-8).validate(), InputError);
}

TEST(Amg, ReuseKeepsAggregatesAndStillMeetsTheTolerance) {
  Poisson s(24, 24, 6);
  auto o = options("cg", "amg", 1e-10);
  o.reuse_preconditioner = 3;
  LinearSolver amg(o);
  LinearSolver fresh(options("cg", "amg", 1e-10));
  std::vector<int> rebuilt;
  for (int k = 0; k < 7; ++k) {
    for (auto &v : s.a.values())
      v *= 1.0 + 0.05 * k; // a new matrix every solve
    std::vector<double> x(s.b.size(), 0.0), x_fresh(x);
    const auto rep = amg.solve(s.a, s.b, x, "p");
    EXPECT_TRUE(rep.converged) << rep.summary();
    EXPECT_TRUE(rep.matrix_updated);
    if (rep.preconditioner_rebuilt)
      rebuilt.push_back(k);
    EXPECT_TRUE(fresh.solve(s.a, s.b, x_fresh, "p").converged);
    EXPECT_LT(max_diff(x, x_fresh, false), 1e-8 * max_abs(x_fresh));
  }
  EXPECT_EQ(rebuilt, (std::vector<int>{0, 3, 6}));
}

TEST(Amg, SameMatrixAgainSharesTheSetUp) {
  Poisson s(16, 16, 4);
  LinearSolver amg(options("cg", "amg", 1e-9));
  std::vector<double> x(s.b.size(), 0.0);
  EXPECT_TRUE(amg.solve(s.a, s.b, x, "p").matrix_updated);
  std::fill(x.begin(), x.end(), 0.0);
  const auto rep = amg.solve(s.a, s.b, x, "p");
  EXPECT_FALSE(rep.matrix_updated);
  EXPECT_TRUE(rep.converged);
}

TEST(Amg, DoesNotInitialisePetsc) {
  if (PetscSession::is_active())
    GTEST_SKIP() << "PETSc already initialised by an earlier test in this process";
  Poisson s(16, 16, 1);
  LinearSolver amg(options("cg", "amg", 1e-9));
  std::vector<double> x(s.b.size(), 0.0);
  EXPECT_TRUE(amg.solve(s.a, s.b, x, "p").converged);
  EXPECT_FALSE(PetscSession::is_active());
  EXPECT_FALSE(amg.options().uses_petsc());
}

} // namespace
} // namespace vtank::linalg
