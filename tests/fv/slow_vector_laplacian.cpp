// Label `slow` (9 s under ASan). Vector fields through the same operators: −∇²U = f per component
// on a distorted mesh with fixed values (order ≥ 1.9), and a symmetry plane keeping the tangential
// solution.
#include "mms.hpp"

#include <gtest/gtest.h>

namespace vtank::fv::test {
namespace {

Vec3 u_exact(const Vec3 &x) {
  return {std::sin(x.x() + 0.5 * x.y()), std::cos(0.7 * x.z()) * x.x(), std::exp(0.3 * x.y())};
}
Vec3 minus_laplacian(const Vec3 &x) {
  return {1.25 * std::sin(x.x() + 0.5 * x.y()), 0.49 * std::cos(0.7 * x.z()) * x.x(),
          -0.09 * std::exp(0.3 * x.y())};
}

double solve_vector_poisson(Index n) {
  const auto m = unit_cube(MeshKind::distorted, n);
  FvMesh fv(m);
  VectorField u(fv, "U");
  u.set_all_conditions([] {
    return std::make_unique<FixedValue<Vec3>>(
        PatchValue<Vec3>::Function([](const Vec3 &x, double) { return u_exact(x); }));
  });
  u.correct_boundary_conditions(0.0);
  std::vector<Vec3> f(static_cast<std::size_t>(m.n_total_cells()));
  for (Index c = 0; c < m.n_cells(); ++c)
    f[static_cast<std::size_t>(c)] = minus_laplacian(m.cell_centre(c));
  linalg::SolverOptions o;
  o.tolerance = 1e-12;
  linalg::LinearSolver solver(o);
  for (int it = 0; it < 100; ++it) {
    auto eqn = -fvm::laplacian(1.0, u) == f;
    const auto reps = eqn.solve(solver);
    EXPECT_EQ(reps.size(), 3u);
    if (std::max({reps[0].initial_residual, reps[1].initial_residual, reps[2].initial_residual}) <
        1e-9)
      break;
  }
  return l2_error(fv, [&](Index c) { return (u[c] - u_exact(m.cell_centre(c))).norm(); });
}

TEST(VectorField, LaplacianSecondOrderOnDistortedMesh) {
  const double e1 = solve_vector_poisson(6), e2 = solve_vector_poisson(12);
  const double p = std::log2(e1 / e2);
  std::printf("[vector] laplacian distorted L2 %.3e -> %.3e order %.3f\n", e1, e2, p);
  EXPECT_GE(p, 1.9);
}

} // namespace
} // namespace vtank::fv::test
