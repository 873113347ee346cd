// gradient = "auto": plain Gauss on meshes whose face centres lie on the lines between the cell
// centres, the skewness-corrected Gauss gradient where they do not (docs/flow-methods.md).
#include "solver_fixtures.hpp"
#include "verification/meshes.hpp"

#include <gtest/gtest.h>

namespace vtank::flow::test {
namespace {

std::unique_ptr<IncompressibleSolver> cavity(const fv::FvMesh &fv, const std::string &gradient) {
  SolverSettings s;
  s.algorithm = Algorithm::simple;
  s.convection = "linear";
  s.gradient = gradient;
  s.reference_point = Vec3(0.05, 0.05, 0.0);
  auto solver = std::make_unique<IncompressibleSolver>(fv, 0.01, cavity_boundaries(1.0), tight(s));
  solver->initialise_fluxes();
  (void)solver->run_steady(1e-10, 60); // 60 iterations: enough to tell the schemes apart
  return solver;
}

/// The checkerboard's face names are xmin … ymax like square(); the z sides become empty.
mesh::PolyMesh checkerboard(Index n) {
  return verification::with_empty_z(
      mesh::checkerboard_polyhedral_slab(Vec3::Zero(), Vec3(1.0, 1.0, 0.1), {n, n}));
}

TEST(SolverGradientAuto, CartesianMeshKeepsPlainGaussBitForBit) {
  const auto mesh = square(1.0, 12);
  const fv::FvMesh fv(mesh);
  const auto a = cavity(fv, "auto");
  const auto b = cavity(fv, "gauss_linear");
  EXPECT_EQ(max_difference(a->velocity(), b->velocity()), 0.0);
  EXPECT_EQ(max_difference(a->pressure(), b->pressure()), 0.0);
}

TEST(SolverGradientAuto, SkewedMeshUsesTheSkewCorrectedGradient) {
  const auto mesh = checkerboard(6);
  const fv::FvMesh fv(mesh);
  const auto a = cavity(fv, "auto");
  const auto b = cavity(fv, "gauss_skew_corrected");
  const auto c = cavity(fv, "gauss_linear");
  EXPECT_EQ(max_difference(a->velocity(), b->velocity()), 0.0);
  EXPECT_EQ(max_difference(a->pressure(), b->pressure()), 0.0);
  // ... and that is a different discretisation from plain Gauss on this mesh.
  EXPECT_GT(max_difference(a->velocity(), c->velocity()), 1e-6);
}

} // namespace
} // namespace vtank::flow::test
