// reuse_preconditioner = N: the preconditioner is built on the first matrix and on every N-th
// changed matrix after it; the solves in between use the stale set-up with the current matrix,
// so they still meet the tolerance and give the solution of a fresh solver to that tolerance.
#include "poisson_grid.hpp"
#include "vtank/linalg/linear_solver.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace vtank::linalg {
namespace {

class ReuseEvery : public ::testing::TestWithParam<std::pair<const char *, const char *>> {};

TEST_P(ReuseEvery, RebuildsEveryNthChangeAndStillConverges) {
  const int nx = 14, ny = 12, nz = 10;
  const auto g = test::grid_faces(nx, ny, nz);
  const auto p = std::make_shared<CsrPattern>(g.n_cells, g.owner, g.neighbour);
  SolverOptions o;
  o.solver = GetParam().first;
  o.preconditioner = GetParam().second;
  o.tolerance = 1e-9;
  o.reuse_preconditioner = 3;
  LinearSolver reusing(o);
  auto fresh_options = o;
  fresh_options.reuse_preconditioner = 0;
  std::vector<double> b(static_cast<std::size_t>(g.n_cells));
  for (std::size_t i = 0; i < b.size(); ++i)
    b[i] = std::cos(0.21 * static_cast<double>(i));
  auto a = test::poisson_matrix(g, p, nx, ny, nz);
  std::vector<double> x(b.size(), 0.0);
  for (int step = 0; step < 7; ++step) {
    // A matrix that drifts like a pressure matrix between SIMPLE iterations: +4 % diagonal.
    for (Index i = 0; i < a.n_rows(); ++i)
      a.add_diag(i, 0.04 * a.diag(i) * (step > 0 ? 1.0 : 0.0));
    const auto rep = reusing.solve(a, b, x, "p");
    ASSERT_TRUE(rep.converged) << "step " << step << ": " << rep.summary();
    EXPECT_TRUE(rep.matrix_updated);
    EXPECT_EQ(rep.preconditioner_rebuilt, step % 3 == 0) << "step " << step;
    std::vector<double> z(b.size(), 0.0);
    const auto fresh = LinearSolver(fresh_options).solve(a, b, z, "p");
    ASSERT_TRUE(fresh.converged);
    EXPECT_TRUE(fresh.preconditioner_rebuilt);
    // Both meet 1e-9 in the normalised residual: the solutions agree to ~1e-7 of |x| ~ O(1).
    double diff = 0.0, scale = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      diff = std::max(diff, std::abs(x[i] - z[i]));
      scale = std::max(scale, std::abs(z[i]));
    }
    EXPECT_LT(diff, 1e-6 * scale) << "step " << step;
    // A rebuilt set-up is that of a fresh solver (same bits); a kept one is not (it was built on
    // an older matrix), which shows that the solver (PETSc's KSP for cg + boomeramg, vtank's own
    // BicgstabSolver for bicgstab + ilu) really kept it.
    if (step % 3 == 0)
      EXPECT_EQ(x, z) << "step " << step;
    else
      EXPECT_NE(x, z) << "step " << step;
    std::fill(x.begin(), x.end(), 0.0);
  }
}

INSTANTIATE_TEST_SUITE_P(Linalg, ReuseEvery,
                         ::testing::Values(std::make_pair("cg", "boomeramg"),
                                           std::make_pair("bicgstab", "ilu")),
                         [](const auto &param_info) {
                           return std::string(param_info.param.first) + "_" +
                                  param_info.param.second;
                         });

} // namespace
} // namespace vtank::linalg
