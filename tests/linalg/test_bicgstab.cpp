// vtank's own BiCGStab with ILU(0) / DILU (bicgstab_solver.hpp, ilu_preconditioner.hpp):
// convergence on a non-symmetric convection–diffusion matrix to the LU solution, exactness of
// both factorisations on a tridiagonal matrix (one iteration), the DILU diagonal where it is
// known in closed form, DILU = ILU(0) on a triangle-free pattern (and not otherwise), the
// stopping rules (tolerance, rel_tol, min_iter, max_iter), a zero right side, zero pivots, an
// exact Krylov breakdown, matrix reuse, and solve_components = three separate solves bit for
// bit. No PETSc.
#include "vtank/core/error.hpp"
#include "vtank/linalg/ilu_preconditioner.hpp"
#include "vtank/linalg/linear_solver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

namespace vtank::linalg {
namespace {

SolverOptions options(const char *pc, double tol, double rel_tol = 0.0) {
  SolverOptions o;
  o.solver = "bicgstab";
  o.preconditioner = pc;
  o.tolerance = tol;
  o.rel_tol = rel_tol;
  return o;
}

/// nx × ny grid, central-difference diffusion + first-order upwind convection with velocity
/// (u, v) (cell Péclet numbers u, v), Dirichlet walls; optionally with diagonal faces
/// (i, j)–(i+1, j+1), which put triangles into the matrix graph (ILU(0) ≠ DILU).
struct ConvectionDiffusion {
  Index n = 0;
  std::vector<Index> owner, neighbour;
  std::shared_ptr<const CsrPattern> pattern;
  std::unique_ptr<CsrMatrix> a;
  std::vector<double> b;
  ConvectionDiffusion(int nx, int ny, double u, double v, bool diagonals = false) {
    n = nx * ny;
    auto id = [&](int i, int j) { return static_cast<Index>(i + nx * j); };
    std::vector<double> up, lo;
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        // Face o→n with flux F ≥ 0 from o to n: a_no −= F (upwind), a_oo += F.
        auto face = [&](int i2, int j2, double f, double d) {
          owner.push_back(id(i, j));
          neighbour.push_back(id(i2, j2));
          up.push_back(-d);
          lo.push_back(-d - f);
        };
        if (i + 1 < nx)
          face(i + 1, j, u, 1.0);
        if (j + 1 < ny)
          face(i, j + 1, v, 1.0);
        if (diagonals && i + 1 < nx && j + 1 < ny)
          face(i + 1, j + 1, 0.0, 0.3);
      }
    pattern = std::make_shared<CsrPattern>(n, owner, neighbour);
    a = std::make_unique<CsrMatrix>(pattern);
    a->set_zero();
    for (std::size_t f = 0; f < owner.size(); ++f) {
      a->add_face(static_cast<Index>(f), up[f], lo[f]);
      a->add_diag(owner[f], -up[f] - (lo[f] - up[f])); // diffusion + outflow
      a->add_diag(neighbour[f], -up[f]);
    }
    for (Index c = 0; c < n; ++c)
      a->add_diag(c, 1.0); // walls
    b.resize(static_cast<std::size_t>(n));
    for (std::size_t c = 0; c < b.size(); ++c)
      b[c] = std::sin(0.3 * static_cast<double>(c)) + 0.2;
  }
  /// OpenFOAM-normalised residual of x for initial guess x0, computed independently.
  [[nodiscard]] double residual(const std::vector<double> &x, const std::vector<double> &x0) const {
    std::vector<double> ax(x.size()), ax0(x.size()), rs(x.size()), ones(x.size(), 1.0);
    a->multiply(x, ax);
    a->multiply(x0, ax0);
    a->multiply(ones, rs);
    double mean = 0.0;
    for (double w : x0)
      mean += w;
    mean /= static_cast<double>(x0.size());
    double nf = 1e-20, r = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      nf += std::abs(ax0[i] - mean * rs[i]) + std::abs(b[i] - mean * rs[i]);
      r += std::abs(b[i] - ax[i]);
    }
    return r / nf;
  }
};

double max_diff(const std::vector<double> &x, const std::vector<double> &y) {
  double d = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i)
    d = std::max(d, std::abs(x[i] - y[i]));
  return d;
}

class Bicgstab : public ::testing::TestWithParam<const char *> {};

TEST_P(Bicgstab, ConvectionDiffusionConvergesToTheLuSolution) {
  const ConvectionDiffusion s(24, 20, 4.0, 1.5);
  LinearSolver lu(SolverOptions::from_map({{"solver", "direct"}, {"tolerance", "1e-14"}}, "lu"));
  std::vector<double> exact(s.b.size(), 0.0);
  ASSERT_TRUE(lu.solve(*s.a, s.b, exact).converged);
  const std::vector<double> x0(s.b.size(), 0.5);
  std::vector<double> x = x0;
  LinearSolver solver(options(GetParam(), 1e-12));
  EXPECT_FALSE(solver.options().uses_petsc());
  const auto rep = solver.solve(*s.a, s.b, x, "T");
  ASSERT_TRUE(rep.converged) << rep.summary();
  EXPECT_EQ(rep.method, std::string("bicgstab+") + GetParam());
  EXPECT_GT(rep.iterations, 3);
  EXPECT_LT(rep.iterations, 60);
  // The reported residuals are the normalised residual as defined (independent computation).
  EXPECT_NEAR(rep.initial_residual, s.residual(x0, x0), 1e-12 * rep.initial_residual);
  EXPECT_NEAR(rep.final_residual, s.residual(x, x0), 1e-6 * rep.final_residual);
  EXPECT_LT(rep.final_residual, 1e-12);
  // Normalised residual 1e-12 of a matrix with condition ~1e3: |x − x_LU| < 1e-8 (x ~ O(1)).
  EXPECT_LT(max_diff(x, exact), 1e-8);
}

TEST_P(Bicgstab, ExactOnATridiagonalMatrixInOneIteration) {
  // A 1-D chain: ILU(0) and DILU are both the exact LU factorisation, so M⁻¹A = I and BiCGStab
  // ends at the first half step.
  const ConvectionDiffusion s(50, 1, 3.0, 0.0);
  std::vector<double> x(s.b.size(), 0.0);
  const auto rep = LinearSolver(options(GetParam(), 1e-13)).solve(*s.a, s.b, x, "T");
  ASSERT_TRUE(rep.converged) << rep.summary();
  EXPECT_EQ(rep.iterations, 1);
  EXPECT_LT(rep.final_residual, 1e-14);
}

TEST_P(Bicgstab, RelTolStopsAtTheFirstIterationThatMeetsIt) {
  const ConvectionDiffusion s(30, 30, 2.0, 2.0);
  auto o = options(GetParam(), 1e-14, 1e-4);
  std::vector<double> x(s.b.size(), 0.0);
  const auto rep = LinearSolver(o).solve(*s.a, s.b, x, "T");
  ASSERT_TRUE(rep.converged) << rep.summary();
  EXPECT_LT(rep.final_residual, 1e-4 * rep.initial_residual);
  EXPECT_GT(rep.final_residual, 1e-14);
  ASSERT_GT(rep.iterations, 1);
  auto fewer = o;
  fewer.max_iter = rep.iterations - 1;
  std::vector<double> z(s.b.size(), 0.0);
  const auto capped = LinearSolver(fewer).solve(*s.a, s.b, z, "T");
  EXPECT_FALSE(capped.converged);
  EXPECT_EQ(capped.iterations, rep.iterations - 1);
  EXPECT_EQ(capped.reason, "iteration cap reached");
  // min_iter: iterations are done even from a converged initial guess (tolerance 1).
  auto at_least = o;
  at_least.tolerance = 1.0;
  at_least.rel_tol = 0.0;
  at_least.min_iter = 2;
  const auto more = LinearSolver(at_least).solve(*s.a, s.b, x, "T");
  EXPECT_EQ(more.iterations, 2);
  EXPECT_TRUE(more.converged);
}

TEST_P(Bicgstab, ZeroRightSide) {
  const ConvectionDiffusion s(12, 10, 1.0, 1.0);
  const std::vector<double> zero(s.b.size(), 0.0);
  // Zero guess: already exact (residual 0), no iteration, no NaN from 0/0.
  std::vector<double> x(s.b.size(), 0.0);
  auto rep = LinearSolver(options(GetParam(), 0.0, 0.1)).solve(*s.a, zero, x, "T");
  EXPECT_TRUE(rep.converged);
  EXPECT_EQ(rep.iterations, 0);
  EXPECT_EQ(rep.initial_residual, 0.0);
  EXPECT_EQ(x, zero);
  // Non-zero guess: iterates to x = 0.
  std::fill(x.begin(), x.end(), 1.0);
  rep = LinearSolver(options(GetParam(), 1e-12)).solve(*s.a, zero, x, "T");
  ASSERT_TRUE(rep.converged) << rep.summary();
  EXPECT_LT(max_diff(x, zero), 1e-9);
}

TEST_P(Bicgstab, ZeroPivotIsARunErrorNamingTheField) {
  ConvectionDiffusion s(6, 5, 0.0, 0.0);
  s.a->values()[static_cast<std::size_t>(s.pattern->diag_pos(0))] = 0.0;
  std::vector<double> x(s.b.size(), 0.0);
  try {
    LinearSolver(options(GetParam(), 1e-10)).solve(*s.a, s.b, x, "Tz");
    FAIL() << "no RunError";
  } catch (const RunError &e) {
    EXPECT_NE(std::string(e.what()).find("'Tz': zero or non-finite pivot in row 0"),
              std::string::npos)
        << e.what();
  }
}

TEST_P(Bicgstab, BreakdownIsReportedNotThrown) {
  // A 2×2 grid (a 4-cycle: ILU(0) = DILU, not exact) with dyadic entries, and b chosen so that
  // (r̂, A M⁻¹ r̂) = 0 exactly for r̂ = r0 = b (found by an exact rational search): the first
  // step breaks down, and a restart with r̂ = r would repeat it, so the solve ends unconverged
  // with reason "breakdown", x untouched and finite.
  const std::vector<Index> o{0, 0, 1, 2}, nb{1, 2, 3, 3};
  const auto p = std::make_shared<CsrPattern>(4, o, nb);
  CsrMatrix a(p);
  a.set_zero();
  a.add_face(0, -1.0, 2.0); // a01, a10
  a.add_face(1, 2.0, 0.5);  // a02, a20
  a.add_face(2, -1.0, 2.0); // a13, a31
  a.add_face(3, 2.0, 1.0);  // a23, a32
  const double d[4] = {2.0, 1.0, 1.0, 2.0};
  for (Index i = 0; i < 4; ++i)
    a.add_diag(i, d[i]);
  const std::vector<double> b{-2.0, -1.0, 0.0, 1.0};
  std::vector<double> x(4, 0.0);
  SolveReport rep;
  ASSERT_NO_THROW(rep = LinearSolver(options(GetParam(), 1e-12)).solve(a, b, x, "T"));
  EXPECT_FALSE(rep.converged);
  EXPECT_EQ(rep.reason, "breakdown");
  EXPECT_EQ(rep.iterations, 1);
  EXPECT_EQ(x, std::vector<double>(4, 0.0));
  EXPECT_NEAR(rep.final_residual, rep.initial_residual, 1e-15);
  // The same matrix with another right side is solved (no breakdown there): the matrix is fine.
  const std::vector<double> b2{1.0, 0.0, 0.0, 0.0};
  std::vector<double> x2(4, 0.0);
  EXPECT_TRUE(LinearSolver(options(GetParam(), 1e-12)).solve(a, b2, x2, "T").converged);
}

TEST_P(Bicgstab, SameMatrixKeepsTheFactorAChangedOneIsSeen) {
  ConvectionDiffusion s(16, 14, 2.0, 1.0);
  LinearSolver solver(options(GetParam(), 1e-11));
  std::vector<double> x(s.b.size(), 0.0), y(x), z(x);
  auto rep = solver.solve(*s.a, s.b, x, "T");
  EXPECT_TRUE(rep.matrix_updated && rep.preconditioner_rebuilt);
  rep = solver.solve(*s.a, s.b, y, "T");
  EXPECT_FALSE(rep.matrix_updated || rep.preconditioner_rebuilt);
  EXPECT_EQ(x, y);
  s.a->add_diag(5, 2.0);
  rep = solver.solve(*s.a, s.b, z, "T");
  EXPECT_TRUE(rep.matrix_updated && rep.preconditioner_rebuilt);
  std::vector<double> fresh(s.b.size(), 0.0);
  LinearSolver(options(GetParam(), 1e-11)).solve(*s.a, s.b, fresh, "T");
  EXPECT_EQ(z, fresh);
}

TEST_P(Bicgstab, ComponentsEqualThreeSeparateSolvesBitForBit) {
  const ConvectionDiffusion s(20, 18, 3.0, 1.0);
  const auto n = s.b.size();
  const bool dilu = std::string(GetParam()) == "dilu";
  // DILU: one modified diagonal per component, so the diagonals may differ; ILU(0): one shared
  // factor, exact per component where the diagonals are equal.
  std::vector<double> diag3(3 * n), b3(3 * n), x3(3 * n, 0.0);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < 3; ++k) {
      diag3[3 * i + k] = s.a->diag(static_cast<Index>(i)) * (dilu ? 1.0 + 0.3 * k : 1.0);
      b3[3 * i + k] = s.b[i] * (1.0 + static_cast<double>(k)) + (k == 2 ? 10.0 : 0.0);
    }
  const auto o = options(GetParam(), 1e-9, 0.01);
  CsrMatrix a3 = *s.a;
  LinearSolver together(o);
  const auto r3 = together.solve_components(a3, diag3, b3, x3, {true, true, true}, "U");
  LinearSolver one(o);
  std::array<int, 3> its{};
  for (std::size_t k = 0; k < 3; ++k) {
    auto vals = a3.values();
    std::vector<double> bk(n), xk(n, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
      vals[static_cast<std::size_t>(s.pattern->diag_pos(static_cast<Index>(i)))] = diag3[3 * i + k];
      bk[i] = b3[3 * i + k];
    }
    const auto r1 = one.solve(a3, bk, xk, "U");
    ASSERT_TRUE(r3[k].converged) << r3[k].summary();
    EXPECT_EQ(r3[k].field, std::string("U") + "xyz"[k]);
    EXPECT_EQ(r1.iterations, r3[k].iterations) << k;
    EXPECT_EQ(r1.initial_residual, r3[k].initial_residual) << k;
    EXPECT_EQ(r1.final_residual, r3[k].final_residual) << k;
    for (std::size_t i = 0; i < n; ++i)
      ASSERT_EQ(xk[i], x3[3 * i + k]) << "component " << k << " row " << i;
    its[k] = r3[k].iterations;
  }
  // The components stopped at different iterations (each was frozen when it had converged).
  EXPECT_TRUE(its[0] != its[1] || its[1] != its[2]) << its[0] << " " << its[1] << " " << its[2];
  // An inactive component is left untouched.
  std::vector<double> x2(3 * n, 7.0);
  const auto r2 = together.solve_components(a3, diag3, b3, x2, {true, false, true}, "U");
  EXPECT_EQ(r2[1].iterations, 0);
  EXPECT_EQ(r2[1].reason, "component not solved");
  for (std::size_t i = 0; i < n; ++i)
    ASSERT_EQ(x2[3 * i + 1], 7.0);
  EXPECT_TRUE(r2[0].converged && r2[2].converged);
}

INSTANTIATE_TEST_SUITE_P(Linalg, Bicgstab, ::testing::Values("ilu", "dilu"),
                         [](const auto &param_info) { return std::string(param_info.param); });

TEST(Dilu, ModifiedDiagonalOfTheOneDimensionalLaplacian) {
  // tridiag(−1, 2, −1): d*_1 = 2, d*_i = 2 − 1/d*_{i−1} = (i + 1)/i.
  const int n = 40;
  std::vector<Index> o, nb;
  for (Index i = 0; i + 1 < n; ++i)
    o.push_back(i), nb.push_back(i + 1);
  const auto p = std::make_shared<CsrPattern>(n, o, nb);
  CsrMatrix a(p);
  a.set_zero();
  for (Index f = 0; f + 1 < n; ++f)
    a.add_face(f, -1.0, -1.0);
  std::vector<double> diag(static_cast<std::size_t>(n), 2.0);
  const bool all[1] = {true};
  IluPreconditioner m;
  m.factor(a, diag, 1, IluPreconditioner::Kind::dilu, all, "T");
  for (int i = 0; i < n; ++i)
    EXPECT_NEAR(m.inverse_diagonal()[static_cast<std::size_t>(i)],
                static_cast<double>(i + 1) / (i + 2), 1e-14);
}

TEST(Dilu, EqualsIlu0WithoutTrianglesAndDiffersWithThem) {
  for (const bool triangles : {false, true}) {
    const ConvectionDiffusion s(9, 7, 1.5, 0.5, triangles);
    std::vector<double> diag(s.b.size());
    for (std::size_t i = 0; i < diag.size(); ++i)
      diag[i] = s.a->diag(static_cast<Index>(i));
    const bool all[1] = {true};
    IluPreconditioner dilu, ilu;
    dilu.factor(*s.a, diag, 1, IluPreconditioner::Kind::dilu, all, "T");
    ilu.factor(*s.a, diag, 1, IluPreconditioner::Kind::ilu0, all, "T");
    std::vector<double> zd(s.b.size()), zi(s.b.size());
    dilu.apply(*s.a, s.b.data(), zd.data());
    ilu.apply(*s.a, s.b.data(), zi.data());
    if (triangles)
      EXPECT_GT(max_diff(zd, zi), 1e-6);
    else
      EXPECT_LT(max_diff(zd, zi), 1e-13);
  }
}

TEST(Dilu, HandComputedThreeByThree) {
  // A full 3×3 matrix (faces 0–1, 0–2, 1–2): d0 = a00, d1 = a11 − a10 a01/d0,
  // d2 = a22 − a20 a02/d0 − a21 a12/d1.
  const std::vector<Index> o{0, 0, 1}, nb{1, 2, 2};
  const auto p = std::make_shared<CsrPattern>(3, o, nb);
  CsrMatrix a(p);
  a.set_zero();
  a.add_face(0, -1.0, -2.0);  // a01, a10
  a.add_face(1, -0.5, -1.5);  // a02, a20
  a.add_face(2, -3.0, -0.25); // a12, a21
  const std::vector<double> diag{4.0, 5.0, 6.0};
  const bool all[1] = {true};
  IluPreconditioner m;
  m.factor(a, diag, 1, IluPreconditioner::Kind::dilu, all, "T");
  const double d0 = 4.0, d1 = 5.0 - 2.0 * 1.0 / d0, d2 = 6.0 - 1.5 * 0.5 / d0 - 0.25 * 3.0 / d1;
  EXPECT_DOUBLE_EQ(m.inverse_diagonal()[0], 1.0 / d0);
  EXPECT_DOUBLE_EQ(m.inverse_diagonal()[1], 1.0 / d1);
  EXPECT_DOUBLE_EQ(m.inverse_diagonal()[2], 1.0 / d2);
}

TEST(SolverOptions, DiluNeedsBicgstab) {
  EXPECT_NO_THROW(options("dilu", 1e-8).validate());
  auto o = options("dilu", 1e-8);
  o.solver = "cg";
  EXPECT_THROW(o.validate(), InputError);
  EXPECT_FALSE(options("ilu", 1e-8).uses_petsc());
  EXPECT_TRUE(
      SolverOptions::from_map({{"solver", "gmres"}, {"preconditioner", "ilu"}}, "g").uses_petsc());
}

} // namespace
} // namespace vtank::linalg
