// Symmetric Gauss–Seidel smoothing solver (solver = "symgs"): converges to the tolerance on an
// SPD Poisson matrix and on a diagonally dominant non-symmetric convection–diffusion matrix,
// gives the Krylov solvers' solution, honours rel_tol / max_iter / n_sweeps, and reports the
// OpenFOAM-normalised residual of what it returns.
#include "poisson_grid.hpp"
#include "vtank/core/error.hpp"
#include "vtank/linalg/linear_solver.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace vtank::linalg {
namespace {

struct System {
  int nx = 12, ny = 10, nz = 8;
  test::GridFaces g = test::grid_faces(nx, ny, nz);
  std::shared_ptr<const CsrPattern> p =
      std::make_shared<CsrPattern>(g.n_cells, g.owner, g.neighbour);
  CsrMatrix a;
  std::vector<double> exact, b;
  /// convection = 0: the SPD Poisson matrix; > 0: upwind convection in +x, +y, +z added (a
  /// non-symmetric M-matrix, weakly diagonally dominant, strictly in rows next to the walls).
  explicit System(double convection) : a(test::poisson_matrix(g, p, nx, ny, nz)) {
    if (convection != 0.0) {
      for (std::size_t f = 0; f < g.owner.size(); ++f) {
        // Upwind flux F = convection from owner to neighbour: a(n,o) −= F, a(o,o) += F.
        a.add_face(static_cast<Index>(f), 0.0, -convection);
        a.add_diag(g.owner[f], convection);
      }
    }
    exact.resize(static_cast<std::size_t>(g.n_cells));
    for (Index i = 0; i < g.n_cells; ++i)
      exact[static_cast<std::size_t>(i)] = std::sin(0.37 * i) + 2.0;
    b.resize(exact.size());
    a.multiply(exact, b);
  }
  [[nodiscard]] double max_error(const std::vector<double> &x) const {
    double e = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i)
      e = std::max(e, std::abs(x[i] - exact[i]));
    return e;
  }
  /// OpenFOAM-normalised residual, computed independently of the solver.
  [[nodiscard]] double residual(const std::vector<double> &x, const std::vector<double> &x0) const {
    std::vector<double> ax(x.size()), ax0(x.size()), ones(x.size(), 1.0), rs(x.size());
    a.multiply(x, ax);
    a.multiply(x0, ax0);
    a.multiply(ones, rs);
    double mean = 0.0;
    for (double v : x0)
      mean += v;
    mean /= static_cast<double>(x0.size());
    double nf = 1e-20, r = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      nf += std::abs(ax0[i] - mean * rs[i]) + std::abs(b[i] - mean * rs[i]);
      r += std::abs(b[i] - ax[i]);
    }
    return r / nf;
  }
};

SolverOptions symgs(double tolerance) {
  SolverOptions o;
  o.solver = "symgs";
  o.tolerance = tolerance;
  o.max_iter = 5000;
  return o;
}

class Matrices : public ::testing::TestWithParam<double> {};

TEST_P(Matrices, ConvergesToToleranceAndMatchesKrylov) {
  const System s(GetParam());
  std::vector<double> x(s.b.size(), 0.0);
  const std::vector<double> x0 = x;
  LinearSolver gs(symgs(1e-10));
  const auto rep = gs.solve(s.a, s.b, x, "phi");
  ASSERT_TRUE(rep.converged) << rep.summary();
  EXPECT_EQ(rep.method, "symgs");
  EXPECT_GT(rep.iterations, 1);
  EXPECT_LT(rep.iterations, 5000);
  EXPECT_LT(rep.final_residual, 1e-10);
  EXPECT_NEAR(rep.initial_residual, s.residual(x0, x0), 1e-12 * rep.initial_residual);
  EXPECT_NEAR(rep.final_residual, s.residual(x, x0), 1e-3 * rep.final_residual);
  // Normalised residual 1e-10 ↔ solution error far below the O(1) field values.
  EXPECT_LT(s.max_error(x), 1e-6);

  SolverOptions krylov;
  krylov.solver = GetParam() == 0.0 ? "cg" : "bicgstab";
  krylov.preconditioner = GetParam() == 0.0 ? "boomeramg" : "ilu";
  krylov.tolerance = 1e-12;
  std::vector<double> y(s.b.size(), 0.0);
  ASSERT_TRUE(LinearSolver(krylov).solve(s.a, s.b, y).converged);
  double diff = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i)
    diff = std::max(diff, std::abs(x[i] - y[i]));
  EXPECT_LT(diff, 1e-6);
}

INSTANTIATE_TEST_SUITE_P(Linalg, Matrices, ::testing::Values(0.0, 1.5), [](const auto &param_info) {
  return std::string(param_info.param == 0.0 ? "SpdPoisson" : "NonSymmetricUpwind");
});

TEST(SmoothSolver, RelTolMaxIterAndSweepsPerCheck) {
  const System s(0.0);
  auto o = symgs(1e-12);
  o.rel_tol = 0.1;
  std::vector<double> x(s.b.size(), 0.0);
  const std::vector<double> x0 = x;
  auto rep = LinearSolver(o).solve(s.a, s.b, x);
  ASSERT_TRUE(rep.converged);
  EXPECT_LT(rep.final_residual, 0.1 * rep.initial_residual);
  EXPECT_GT(rep.final_residual, 1e-12);
  // One sweep fewer would not have met rel_tol: the stop is at the first sweep that does.
  auto fewer = o;
  fewer.max_iter = rep.iterations - 1;
  std::vector<double> z(x0);
  if (fewer.max_iter >= 1) {
    EXPECT_FALSE(LinearSolver(fewer).solve(s.a, s.b, z).converged);
  }

  o.rel_tol = 0.0;
  o.max_iter = 7;
  std::fill(x.begin(), x.end(), 0.0);
  rep = LinearSolver(o).solve(s.a, s.b, x);
  EXPECT_FALSE(rep.converged);
  EXPECT_EQ(rep.iterations, 7);
  EXPECT_NEAR(rep.final_residual, s.residual(x, x0), 1e-9 * rep.final_residual);

  o.max_iter = 5000;
  o.tolerance = 1e-8;
  o.n_sweeps = 4;
  std::fill(x.begin(), x.end(), 0.0);
  rep = LinearSolver(o).solve(s.a, s.b, x);
  ASSERT_TRUE(rep.converged);
  EXPECT_EQ(rep.iterations % 4, 0);
}

TEST(SmoothSolver, ConvergedGuessSkipsAndZeroDiagonalIsRunError) {
  const System s(0.0);
  std::vector<double> x = s.exact;
  const auto rep = LinearSolver(symgs(1e-8)).solve(s.a, s.b, x);
  EXPECT_TRUE(rep.converged);
  EXPECT_EQ(rep.iterations, 0);
  EXPECT_EQ(x, s.exact);

  CsrMatrix z(s.p);
  z.set_zero();
  std::vector<double> y(s.b.size(), 1.0);
  EXPECT_THROW((void)LinearSolver(symgs(1e-8)).solve(z, s.b, y), RunError);
}

} // namespace
} // namespace vtank::linalg
