// Time derivatives: observed order of implicit Euler (1), BDF2 (2) and Crank–Nicolson (2) on
// dφ/dt = −λ φ + s(t); discrete space conservation law on a moving (stretching) mesh.
#include "mms.hpp"

#include <gtest/gtest.h>

namespace vtank::fv::test {
namespace {

// dφ/dt = −λ(φ − cos t) − sin t has the solution φ = cos t + (φ0 − 1) e^{−λt}; φ0 = 1 → cos t.
double integrate(const std::string &scheme, int n_steps, double t_end = 2.0) {
  const auto m = mesh::box_mesh(Vec3::Zero(), Vec3::Ones(), {2, 2, 2});
  FvMesh fv(m);
  ScalarField phi(fv, "phi", 1.0);
  phi.set_all_conditions([] { return std::make_unique<ZeroGradient<double>>(); });
  phi.correct_boundary_conditions(0.0);
  const double lambda = 3.0;
  TimeState time(0.0, t_end / n_steps, scheme);
  linalg::SolverOptions o = linalg::SolverOptions::asymmetric_default();
  o.tolerance = 1e-14;
  linalg::LinearSolver solver(o);
  std::vector<double> sp(8, lambda), s(8);
  for (int i = 0; i < n_steps; ++i) {
    time.advance();
    phi.store_old_time();
    const double t = time.time();
    std::fill(s.begin(), s.end(), lambda * std::cos(t) - std::sin(t));
    auto eqn = fvm::ddt(time, phi) + fvm::Sp(sp, phi) == s;
    eqn.solve(solver);
  }
  return std::abs(phi[0] - std::cos(t_end));
}

struct TimeCase {
  const char *scheme;
  double min_order, max_order;
};
class TimeOrder : public ::testing::TestWithParam<TimeCase> {};

TEST_P(TimeOrder, ObservedOrder) {
  const auto &c = GetParam();
  const double e1 = integrate(c.scheme, 40), e2 = integrate(c.scheme, 80);
  const double p = std::log2(e1 / e2);
  std::printf("[ddt] %-15s error %.3e -> %.3e order %.3f\n", c.scheme, e1, e2, p);
  EXPECT_GE(p, c.min_order);
  EXPECT_LE(p, c.max_order);
}

INSTANTIATE_TEST_SUITE_P(Fv, TimeOrder,
                         ::testing::Values(TimeCase{"euler", 0.9, 1.1}, TimeCase{"bdf2", 1.9, 2.1},
                                           TimeCase{"crank_nicolson", 1.9, 2.1}));

// The mesh stretches in x as x(t) = x0 (1 + 0.3 sin t): faces normal to x sweep δV = S·Δx_f,
// the others move in their own plane (δV = 0). Then ddt(1) − Σ_faces V̇ = 0 in every cell, for
// Euler and BDF2, with a varying step.
TEST(TimeState, DiscreteSpaceConservationOnMovingMesh) {
  for (const std::string scheme : {"euler", "bdf2"}) {
    const auto base = mesh::box_mesh(Vec3::Zero(), Vec3::Ones(), {3, 2, 2});
    auto at = [&](double t) {
      std::vector<Vec3> p = base.points();
      for (auto &x : p)
        x.x() *= 1.0 + 0.3 * std::sin(t);
      return mesh::with_points(base, p);
    };
    TimeState time(0.0, 0.1, scheme);
    auto previous = at(0.0);
    std::vector<double> swept_old(static_cast<std::size_t>(base.n_faces()), 0.0);
    for (int step = 0; step < 4; ++step) {
      time.set_dt(0.1 + 0.05 * step);
      time.store_volumes(previous.cell_volumes());
      time.advance();
      const auto now = at(time.time());
      std::vector<double> swept(swept_old.size());
      for (Index f = 0; f < now.n_faces(); ++f) {
        const Vec3 s = 0.5 * (now.face_area(f) + previous.face_area(f));
        swept[static_cast<std::size_t>(f)] = s.dot(now.face_centre(f) - previous.face_centre(f));
      }
      const auto vdot = time.mesh_flux(swept, swept_old);
      FvMesh fv(now);
      ScalarField one(fv, "one", 1.0);
      one.set_all_conditions([] { return std::make_unique<ZeroGradient<double>>(); });
      one.correct_boundary_conditions(time.time());
      one.store_old_time();
      one.store_old_time();
      const auto eqn = fvm::ddt(time, one);
      const auto r = eqn.residual(); // b − A·1 = −ddt(V)
      std::vector<double> net(static_cast<std::size_t>(now.n_cells()), 0.0);
      for (Index f = 0; f < now.n_faces(); ++f) {
        net[static_cast<std::size_t>(now.owner(f))] += vdot[static_cast<std::size_t>(f)];
        if (now.is_internal(f))
          net[static_cast<std::size_t>(now.neighbour(f))] -= vdot[static_cast<std::size_t>(f)];
      }
      for (Index c = 0; c < now.n_cells(); ++c) {
        ASSERT_NEAR(-r[static_cast<std::size_t>(c)], net[static_cast<std::size_t>(c)], 1e-13)
            << scheme << " step " << step << " cell " << c;
      }
      EXPECT_GT(std::abs(net[0]), 1e-4); // the mesh does move
      swept_old = swept;
      previous = now;
    }
  }
}

TEST(TimeState, UnknownSchemeIsInputError) {
  try {
    TimeState t(0.0, 0.1, "bdf");
    FAIL();
  } catch (const InputError &e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'bdf2'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(TimeState(0.0, -1.0, "euler"), InputError);
}

} // namespace
} // namespace vtank::fv::test
