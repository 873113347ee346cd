// LinearSolver::solve_components (momentum-like vector equations: one off-diagonal matrix, a
// diagonal per component): symgs sweeps the three components in one matrix pass and must give
// bit-identical solutions, sweep counts and residuals to three separate solves with each
// diagonal written into the matrix; inactive components stay untouched; a component already
// converged at its initial guess does no sweeps while the others go on; other solvers
// (bicgstab) solve the components one by one.
#include "poisson_grid.hpp"
#include "vtank/linalg/linear_solver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

namespace vtank::linalg {
namespace {

struct VectorSystem {
  int nx = 11, ny = 9, nz = 7;
  test::GridFaces g = test::grid_faces(nx, ny, nz);
  std::shared_ptr<const CsrPattern> p =
      std::make_shared<CsrPattern>(g.n_cells, g.owner, g.neighbour);
  CsrMatrix a;
  std::vector<double> diag, b, x0;
  /// Upwind convection–diffusion off-diagonals; the diagonal of component k differs at the
  /// wall cells (as a slip/symmetry wall's per-component boundary coefficient) and by its
  /// relaxation factor (0.9, 0.7, 0.5: the components need different sweep counts).
  VectorSystem() : a(test::poisson_matrix(g, p, nx, ny, nz)) {
    for (std::size_t f = 0; f < g.owner.size(); ++f) {
      a.add_face(static_cast<Index>(f), 0.0, -0.8);
      a.add_diag(g.owner[f], 0.8);
    }
    const auto n = static_cast<std::size_t>(g.n_cells);
    diag.resize(3 * n);
    b.resize(3 * n);
    x0.resize(3 * n);
    for (std::size_t i = 0; i < n; ++i) {
      const bool wall = i % static_cast<std::size_t>(nx) == 0;
      for (std::size_t k = 0; k < 3; ++k) {
        const double relax = 0.9 - 0.2 * static_cast<double>(k);
        diag[3 * i + k] =
            a.diag(static_cast<Index>(i)) / relax + (wall ? 0.5 * static_cast<double>(k) : 0.0);
        b[3 * i + k] = std::sin(0.13 * static_cast<double>(i) + static_cast<double>(k)) + 0.3;
        x0[3 * i + k] = 0.1 * std::cos(0.07 * static_cast<double>(i * (k + 1)));
      }
    }
  }
  /// Component k alone: the diagonal written into a, b and x as contiguous vectors.
  SolveReport solve_one(LinearSolver &s, std::size_t k, std::vector<double> &x) {
    const auto n = static_cast<std::size_t>(g.n_cells);
    auto vals = a.values();
    std::vector<double> bk(n), xk(n);
    for (std::size_t i = 0; i < n; ++i) {
      vals[static_cast<std::size_t>(p->diag_pos(static_cast<Index>(i)))] = diag[3 * i + k];
      bk[i] = b[3 * i + k];
      xk[i] = x[3 * i + k];
    }
    auto rep = s.solve(a, bk, xk, std::string("U") + "xyz"[k]);
    for (std::size_t i = 0; i < n; ++i)
      x[3 * i + k] = xk[i];
    return rep;
  }
};

SolverOptions symgs(const char *tol, const char *rel_tol, int n_sweeps = 1) {
  return SolverOptions::from_map({{"solver", "symgs"},
                                  {"tolerance", tol},
                                  {"rel_tol", rel_tol},
                                  {"n_sweeps", std::to_string(n_sweeps)}},
                                 "test");
}

void expect_same(const SolveReport &a, const SolveReport &b) {
  EXPECT_EQ(a.field, b.field);
  EXPECT_EQ(a.iterations, b.iterations) << a.field;
  EXPECT_EQ(a.initial_residual, b.initial_residual) << a.field;
  EXPECT_EQ(a.final_residual, b.final_residual) << a.field;
  EXPECT_EQ(a.converged, b.converged) << a.field;
}

TEST(SolveComponents, SymgsBitIdenticalToSeparateSolves) {
  bool counts_differ = false;
  for (const auto &o : {symgs("1e-9", "0"), symgs("1e-5", "0.1"), symgs("1e-9", "0", 3)}) {
    VectorSystem sys;
    LinearSolver block(o), single(o);
    std::vector<double> xb = sys.x0, xs = sys.x0;
    const auto rb = block.solve_components(sys.a, sys.diag, sys.b, xb, {true, true, true}, "U");
    for (std::size_t k = 0; k < 3; ++k)
      expect_same(rb[k], sys.solve_one(single, k, xs));
    for (std::size_t i = 0; i < xb.size(); ++i)
      ASSERT_EQ(xb[i], xs[i]) << "entry " << i;
    EXPECT_GE(rb[0].iterations, 2);
    EXPECT_TRUE(rb[0].converged && rb[1].converged && rb[2].converged);
    counts_differ |= rb[0].iterations != rb[2].iterations;
  }
  // Some components needed other sweep counts than others (their diagonals and right sides
  // differ), so the freezing of converged components was exercised.
  EXPECT_TRUE(counts_differ);
}

TEST(SolveComponents, InactiveAndAlreadyConvergedComponents) {
  VectorSystem sys;
  const auto o = symgs("1e-8", "0");
  LinearSolver block(o), single(symgs("1e-13", "0"));
  // Component y starts from the solution of a separate, tighter solve: no sweeps, unchanged.
  std::vector<double> xs = sys.x0;
  sys.solve_one(single, 1, xs);
  std::vector<double> xb = sys.x0;
  for (std::size_t i = 0; i < xb.size() / 3; ++i)
    xb[3 * i + 1] = xs[3 * i + 1];
  const std::vector<double> start = xb;
  const auto rb = block.solve_components(sys.a, sys.diag, sys.b, xb, {true, true, false}, "U");
  EXPECT_EQ(rb[1].iterations, 0);
  EXPECT_TRUE(rb[1].converged);
  EXPECT_EQ(rb[2].iterations, 0);
  EXPECT_EQ(rb[2].field, "Uz");
  std::vector<double> xx = sys.x0;
  LinearSolver single_x(o);
  const auto rx = sys.solve_one(single_x, 0, xx);
  expect_same(rb[0], rx);
  EXPECT_GT(rb[0].iterations, 5);
  for (std::size_t i = 0; i < xb.size() / 3; ++i) {
    ASSERT_EQ(xb[3 * i], xx[3 * i]);
    ASSERT_EQ(xb[3 * i + 1], start[3 * i + 1]); // already converged: untouched
    ASSERT_EQ(xb[3 * i + 2], start[3 * i + 2]); // inactive: untouched
  }
}

TEST(SolveComponents, KrylovSolverSolvesComponentsInTurn) {
  VectorSystem sys;
  const auto o = SolverOptions::from_map(
      {{"solver", "bicgstab"}, {"preconditioner", "bjacobi_ilu"}, {"tolerance", "1e-10"}}, "test");
  LinearSolver block(o), single(o);
  std::vector<double> xb = sys.x0, xs = sys.x0;
  const auto rb = block.solve_components(sys.a, sys.diag, sys.b, xb, {true, true, true}, "U");
  for (std::size_t k = 0; k < 3; ++k) {
    const auto rs = sys.solve_one(single, k, xs);
    EXPECT_TRUE(rb[k].converged);
    EXPECT_EQ(rb[k].iterations, rs.iterations);
  }
  for (std::size_t i = 0; i < xb.size(); ++i)
    ASSERT_NEAR(xb[i], xs[i], 1e-12 * (1.0 + std::abs(xs[i])));
}

TEST(SolveComponents, SizeMismatchThrows) {
  VectorSystem sys;
  LinearSolver s(symgs("1e-6", "0"));
  std::vector<double> x(3);
  EXPECT_THROW(s.solve_components(sys.a, sys.diag, sys.b, x, {true, true, true}), RunError);
}

} // namespace
} // namespace vtank::linalg
