// PETSc solves of a 3-D Poisson problem: every solver/preconditioner pair converges to the exact
// discrete solution, options (tolerance, max_iter, min_iter, rel_tol) are honoured, and the
// normalised residual matches its definition.
#include "poisson_grid.hpp"
#include "vtank/core/error.hpp"
#include "vtank/linalg/linear_solver.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace vtank::linalg {
namespace {

struct Problem {
  int nx = 20, ny = 16, nz = 12;
  test::GridFaces g = test::grid_faces(nx, ny, nz);
  std::shared_ptr<const CsrPattern> p =
      std::make_shared<CsrPattern>(g.n_cells, g.owner, g.neighbour);
  CsrMatrix a = test::poisson_matrix(g, p, nx, ny, nz);
  std::vector<double> exact, b;
  Problem() {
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
  // OpenFOAM normalised residual, computed independently of the solver.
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

struct Case {
  const char *solver, *pc;
};

class AllSolvers : public ::testing::TestWithParam<Case> {};

TEST_P(AllSolvers, PoissonConvergesToDiscreteSolution) {
  Problem pb;
  SolverOptions o;
  o.solver = GetParam().solver;
  o.preconditioner = GetParam().pc;
  o.tolerance = 1e-10;
  LinearSolver s(o);
  std::vector<double> x(pb.exact.size(), 0.0), x0 = x;
  const auto rep = s.solve(pb.a, pb.b, x, "p");
  EXPECT_TRUE(rep.converged) << rep.summary() << " " << rep.reason;
  EXPECT_LT(rep.final_residual, 1e-10);
  EXPECT_NEAR(rep.initial_residual, pb.residual(x0, x0), 1e-12);
  EXPECT_NEAR(rep.final_residual, pb.residual(x, x0), 1e-13);
  // Normalised residual 1e-10 on a ~5000-cell Poisson problem leaves an error ≪ 1e-6.
  EXPECT_LT(pb.max_error(x), 1e-6) << rep.summary();
  if (o.solver != std::string("direct")) {
    EXPECT_GT(rep.iterations, 0);
    EXPECT_LT(rep.iterations, 400) << rep.summary();
  }
}

INSTANTIATE_TEST_SUITE_P(Linalg, AllSolvers,
                         ::testing::Values(Case{"cg", "boomeramg"}, Case{"cg", "gamg"},
                                           Case{"cg", "jacobi"}, Case{"bicgstab", "bjacobi_ilu"},
                                           Case{"gmres", "bjacobi_ilu"}, Case{"gmres", "ilu"},
                                           Case{"direct", "none"}));

TEST(LinearSolver, AmgNeedsFewIterations) {
  Problem pb;
  SolverOptions amg;
  amg.tolerance = 1e-8;
  SolverOptions jac = amg;
  jac.preconditioner = "jacobi";
  std::vector<double> x1(pb.exact.size(), 0.0), x2 = x1;
  const auto r_amg = LinearSolver(amg).solve(pb.a, pb.b, x1, "p");
  const auto r_jac = LinearSolver(jac).solve(pb.a, pb.b, x2, "p");
  EXPECT_LE(r_amg.iterations, 15) << r_amg.summary();
  EXPECT_GT(r_jac.iterations, 2 * r_amg.iterations) << r_jac.summary();
}

TEST(LinearSolver, MaxIterIsHonouredAndReported) {
  Problem pb;
  SolverOptions o;
  o.preconditioner = "none";
  o.tolerance = 1e-12;
  o.max_iter = 3;
  std::vector<double> x(pb.exact.size(), 0.0);
  const auto rep = LinearSolver(o).solve(pb.a, pb.b, x, "p");
  EXPECT_EQ(rep.iterations, 3);
  EXPECT_FALSE(rep.converged);
  EXPECT_LT(rep.final_residual, rep.initial_residual);
}

TEST(LinearSolver, RelTolStopsEarlierThanTolerance) {
  Problem pb;
  SolverOptions o;
  o.preconditioner = "jacobi";
  o.tolerance = 1e-12;
  o.rel_tol = 1e-2;
  std::vector<double> x(pb.exact.size(), 0.0);
  const auto rep = LinearSolver(o).solve(pb.a, pb.b, x, "p");
  EXPECT_TRUE(rep.converged);
  EXPECT_LT(rep.final_residual, 1e-2 * rep.initial_residual);
  EXPECT_GT(rep.final_residual, 1e-12);
}

TEST(LinearSolver, ConvergedGuessSkipsUnlessMinIter) {
  Problem pb;
  SolverOptions o;
  o.tolerance = 1e-6;
  // A guess within the tolerance (but not exact, so that Krylov iterations can still run).
  std::vector<double> x = pb.exact;
  for (std::size_t i = 0; i < x.size(); ++i)
    x[i] += 1e-9 * std::cos(0.1 * static_cast<double>(i));
  LinearSolver s(o);
  auto rep = s.solve(pb.a, pb.b, x, "p");
  EXPECT_EQ(rep.iterations, 0);
  EXPECT_TRUE(rep.converged);
  EXPECT_LT(rep.initial_residual, 1e-6);
  o.min_iter = 2;
  rep = LinearSolver(o).solve(pb.a, pb.b, x, "p");
  EXPECT_GE(rep.iterations, 2);
}

TEST(LinearSolver, ReusesPetscObjectsWhenValuesChange) {
  Problem pb;
  LinearSolver s(SolverOptions{});
  std::vector<double> x(pb.exact.size(), 0.0);
  ASSERT_TRUE(s.solve(pb.a, pb.b, x, "p").converged);
  // Scale the matrix by 2: the solution halves.
  for (double &v : pb.a.values())
    v *= 2.0;
  std::fill(x.begin(), x.end(), 0.0);
  const auto rep = s.solve(pb.a, pb.b, x, "p");
  ASSERT_TRUE(rep.converged);
  for (std::size_t i = 0; i < x.size(); ++i)
    ASSERT_NEAR(x[i], 0.5 * pb.exact[i], 1e-4);
}

TEST(LinearSolver, SummaryReadsLikeOpenFoam) {
  Problem pb;
  std::vector<double> x(pb.exact.size(), 0.0);
  const auto rep = LinearSolver(SolverOptions{}).solve(pb.a, pb.b, x, "p");
  EXPECT_NE(rep.summary().find("cg+boomeramg: Solving for p, Initial residual = "),
            std::string::npos);
}

} // namespace
} // namespace vtank::linalg
