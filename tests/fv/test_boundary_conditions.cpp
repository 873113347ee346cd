// Boundary conditions: exact solutions they must reproduce, their face values, time tables,
// and the input errors for bad patch/condition/scheme names.
#include "mms.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <new>

namespace vtank::fv::test {
namespace {

linalg::LinearSolver tight_solver() {
  linalg::SolverOptions o;
  o.tolerance = 1e-14;
  return linalg::LinearSolver(o);
}

// −Γ T'' = 0 with T(0) = 1 and a fixed flux Γ ∂T/∂n = q at x = 2: T = 1 + (q/Γ) x, which the
// scheme reproduces exactly: zero gradient on the side patches of the Cartesian mesh; on the
// distorted mesh (non-orthogonal correction iterated) the sides carry the exact values, because
// zero-gradient face values φ_b = φ_P are only first-order where x_f − x_P is not normal.
TEST(BoundaryConditions, FixedValuePlusFixedFluxGiveTheLinearProfile) {
  for (bool distorted : {false, true}) {
    auto m = mesh::box_mesh(Vec3::Zero(), Vec3(2.0, 1.0, 1.0), {8, 4, 4});
    if (distorted)
      m = mesh::distort_mesh(m, 0.15, 7u);
    FvMesh fv(m);
    ScalarField t(fv, "T");
    const double gamma = 0.5, q = 0.25;
    if (distorted) {
      t.set_all_conditions([&] {
        return std::make_unique<FixedValue<double>>(PatchValue<double>::Function(
            [=](const Vec3 &x, double) { return 1.0 + q / gamma * x.x(); }));
      });
    } else {
      t.set_all_conditions([] { return std::make_unique<ZeroGradient<double>>(); });
    }
    t.set_condition("xmin", std::make_unique<FixedValue<double>>(1.0));
    t.set_condition("xmax", std::make_unique<FixedGradient<double>>(q / gamma));
    t.correct_boundary_conditions(0.0);
    auto solver = tight_solver();
    for (int it = 0; it < 100; ++it) {
      auto eqn = fvm::laplacian(gamma, t);
      if (eqn.solve(solver)[0].initial_residual < 1e-12)
        break;
    }
    double e = 0.0;
    for (Index c = 0; c < m.n_cells(); ++c) {
      e = std::max(e, std::abs(t[c] - (1.0 + q / gamma * m.cell_centre(c).x())));
    }
    EXPECT_LT(e, 1e-9) << (distorted ? "distorted" : "cartesian");
    const Index fxmax = m.patches()[static_cast<std::size_t>(m.find_patch("xmax"))].start;
    EXPECT_NEAR(t.boundary_value(fxmax), 1.0 + q / gamma * 2.0, 1e-9);
  }
}

TEST(BoundaryConditions, MixedInterpolatesBetweenValueAndGradient) {
  const auto m = mesh::box_mesh(Vec3::Zero(), Vec3::Ones(), {2, 2, 2});
  FvMesh fv(m);
  ScalarField t(fv, "T", 3.0);
  t.set_all_conditions([] {
    return std::make_unique<Mixed<double>>(PatchValue<double>(5.0), PatchValue<double>(2.0),
                                           PatchValue<double>(0.25));
  });
  t.correct_boundary_conditions(0.0);
  const Index f = m.n_internal_faces();
  // δ = 1/(n·d) = 4 on a 2-cell unit box: φ_b = ¼·5 + ¾·(3 + 2/4).
  EXPECT_NEAR(t.boundary_value(f), 0.25 * 5.0 + 0.75 * 3.5, 1e-12);
  EXPECT_NEAR(t.coeffs(f).fraction, 0.25, 1e-15);
}

TEST(BoundaryConditions, InletOutletSwitchesWithTheFluxSign) {
  const auto m = mesh::box_mesh(Vec3::Zero(), Vec3::Ones(), {3, 3, 3});
  FvMesh fv(m);
  const auto flux = fvc::flux(fv, [](const Vec3 &) { return Vec3(1.0, 0.0, 0.0); });
  ScalarField c(fv, "c", 0.2);
  c.set_all_conditions(
      [&] { return std::make_unique<InletOutlet<double>>(PatchValue<double>(1.0), flux); });
  c.correct_boundary_conditions(0.0);
  const auto &in = m.patches()[static_cast<std::size_t>(m.find_patch("xmin"))];
  const auto &out = m.patches()[static_cast<std::size_t>(m.find_patch("xmax"))];
  EXPECT_DOUBLE_EQ(c.boundary_value(in.start), 1.0);  // inflow: prescribed
  EXPECT_DOUBLE_EQ(c.boundary_value(out.start), 0.2); // outflow: zero gradient
}

TEST(BoundaryConditions, SymmetryRemovesTheNormalComponent) {
  const auto m = mesh::distort_mesh(mesh::box_mesh(Vec3::Zero(), Vec3::Ones(), {3, 3, 3}), 0.1, 3u);
  FvMesh fv(m);
  VectorField u(fv, "U", Vec3(1.0, 2.0, 3.0));
  u.set_all_conditions([] { return std::make_unique<Symmetry<Vec3>>(); });
  u.correct_boundary_conditions(0.0);
  for (Index f = m.n_internal_faces(); f < m.n_faces(); ++f) {
    const Vec3 n = fv.normal(f);
    ASSERT_NEAR(u.boundary_value(f).dot(n), 0.0, 1e-14);
    ASSERT_NEAR((u.boundary_value(f) - (Vec3(1, 2, 3) - n.dot(Vec3(1, 2, 3)) * n)).norm(), 0.0,
                1e-14);
  }
}

TEST(BoundaryConditions, MovingWallIsRigidBodyVelocityAndTablesInterpolate) {
  const auto m = mesh::box_mesh(Vec3::Zero(), Vec3::Ones(), {2, 2, 2});
  FvMesh fv(m);
  VectorField u(fv, "U");
  const TimeTable<Vec3> vc({0.0, 1.0}, {Vec3(0, 0, 0), Vec3(2, 0, 0)});
  u.set_all_conditions([&] {
    return moving_wall([](double) { return Vec3(0.5, 0.5, 0.5); }, [vc](double t) { return vc(t); },
                       [](double t) { return Vec3(0, 0, 0.1 * t); });
  });
  u.correct_boundary_conditions(0.5);
  const Index f = m.n_internal_faces();
  const Vec3 x = m.face_centre(f);
  const Vec3 expected = Vec3(1.0, 0, 0) + Vec3(0, 0, 0.05).cross(x - Vec3(0.5, 0.5, 0.5));
  EXPECT_NEAR((u.boundary_value(f) - expected).norm(), 0.0, 1e-14);
  EXPECT_EQ(u.condition(0)->type(), "moving_wall");
  EXPECT_THROW(TimeTable<double>({0.0, 0.0}, {1.0, 2.0}), InputError);
  EXPECT_THROW(TimeTable<double>({0.0, 1.0}, {1.0}), InputError);
}

// A face no condition has evaluated yet (a patch before set_condition) holds zero coefficients,
// also for vectors: constructed over memory that held other bytes, every entry must be 0.
TEST(BoundaryConditions, DefaultFaceCoefficientsAreZero) {
  alignas(FaceCoeffs<Vec3>) unsigned char buffer[sizeof(FaceCoeffs<Vec3>)];
  std::memset(buffer, 0xff, sizeof buffer);
  const auto *c = new (buffer) FaceCoeffs<Vec3>;
  for (const Vec3 *v : {&c->vi, &c->vb, &c->gi, &c->gb})
    EXPECT_EQ(*v, Vec3::Zero());
  EXPECT_EQ(c->fraction, 0.0);
  c->~FaceCoeffs();
}

TEST(BoundaryConditions, BadNamesAreInputErrors) {
  const auto m = mesh::box_mesh(Vec3::Zero(), Vec3::Ones(), {2, 2, 2});
  FvMesh fv(m);
  ScalarField t(fv, "T");
  try {
    t.set_condition("inlet", std::make_unique<ZeroGradient<double>>());
    FAIL();
  } catch (const InputError &e) {
    EXPECT_NE(std::string(e.what()).find("no patch 'inlet' in the mesh (patches: xmin, xmax"),
              std::string::npos)
        << e.what();
  }
  t.set_condition("xmin", std::make_unique<ZeroGradient<double>>());
  try {
    t.correct_boundary_conditions(0.0);
    FAIL();
  } catch (const InputError &e) {
    EXPECT_NE(std::string(e.what()).find("no boundary condition on patch 'xmax'"),
              std::string::npos)
        << e.what();
  }
  try {
    (void)make_convection_scheme("vanleer");
    FAIL();
  } catch (const InputError &e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'van_leer'"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)make_convection_scheme("blended"), InputError);
  EXPECT_THROW((void)make_convection_scheme("blended 1.5"), InputError);
  EXPECT_THROW((void)make_convection_scheme("upwind 1"), InputError);
  EXPECT_THROW((void)LaplacianScheme::parse("orthogonal"), InputError);
  EXPECT_EQ(make_convection_scheme("gamma 0.5")->name(), "gamma");
}

} // namespace
} // namespace vtank::fv::test
