// 2-D meshes (one layer of cells between empty patches): the velocity normal to the empty
// patches is not solved and must stay exactly zero, in SIMPLE and in PISO, also where ∇p and H/A
// have a rounding-level component in that direction (a distorted, not axis-aligned mesh).
#include "solver_fixtures.hpp"

#include <cmath>
#include <gtest/gtest.h>

namespace vtank::flow::test {
namespace {

using poiseuille::channel_boundaries;
using poiseuille::distorted_channel;
using poiseuille::kNu;
using poiseuille::settings;

double max_out_of_plane(const fv::VolField<Vec3> &u) {
  double m = 0.0;
  for (Index c = 0; c < u.fv_mesh().mesh().n_cells(); ++c)
    m = std::max(m, std::abs(u[c].z()));
  return m;
}

TEST(SolverTwoD, OutOfPlaneVelocityStaysZero) {
  // Planar, but distorted in-plane: non-orthogonal, skewed faces.
  const auto mesh = distorted_channel(8);
  const fv::FvMesh fv(mesh);
  for (const auto algorithm : {Algorithm::simplec, Algorithm::piso}) {
    auto s = settings(algorithm);
    s.convection = "linear_upwind";
    s.relax_u = 0.9;
    IncompressibleSolver solver(fv, kNu, channel_boundaries(), s);
    solver.initialise_fluxes();
    for (int i = 0; i < 200; ++i)
      (void)solver.advance(); // a SIMPLEC iteration or a PISO time step
    EXPECT_EQ(max_out_of_plane(solver.velocity()), 0.0)
        << (algorithm == Algorithm::piso ? "piso" : "simplec");
  }
}

} // namespace
} // namespace vtank::flow::test
