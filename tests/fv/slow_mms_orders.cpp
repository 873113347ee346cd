// Observed order of steady convection–diffusion (manufactured solution, tests/fv/mms.hpp):
// second-order schemes ≥ 1.9, upwind ≈ 1, on Cartesian, randomly distorted hex, tetrahedral,
// polyhedral (split-hex checkerboard, median dual) and 2-D meshes. Label `slow`: about 5 s in
// Release, too slow for the unoptimised sanitizer build.
#include "mms.hpp"

namespace vtank::fv::test {
namespace {

class MmsOrderSlow : public ::testing::TestWithParam<OrderCase> {};
TEST_P(MmsOrderSlow, ObservedOrder) { check_order(GetParam()); }
INSTANTIATE_TEST_SUITE_P(
    FvSlow, MmsOrderSlow,
    ::testing::Values(OrderCase{MeshKind::cartesian, "central", 8, 16, 1.9, 2.5},
                      OrderCase{MeshKind::cartesian, "linear", 8, 16, 1.9, 2.2},
                      OrderCase{MeshKind::cartesian, "linear_upwind", 8, 16, 1.9, 2.5},
                      OrderCase{MeshKind::cartesian, "van_leer", 8, 16, 1.9, 2.5},
                      OrderCase{MeshKind::cartesian, "limited_linear 1", 8, 16, 1.9, 2.3},
                      OrderCase{MeshKind::cartesian, "gamma 1", 8, 16, 1.9, 2.3},
                      OrderCase{MeshKind::cartesian, "upwind", 8, 16, 0.8, 1.2},
                      OrderCase{MeshKind::distorted, "central", 8, 16, 1.9, 2.5},
                      OrderCase{MeshKind::distorted, "linear_upwind", 8, 16, 1.9, 2.5},
                      OrderCase{MeshKind::distorted, "van_leer", 8, 16, 1.9, 2.5},
                      OrderCase{MeshKind::distorted, "upwind", 8, 16, 0.8, 1.2},
                      OrderCase{MeshKind::tetrahedral, "linear_upwind", 8, 16, 1.9, 2.3},
                      OrderCase{MeshKind::tetrahedral, "upwind", 8, 16, 0.8, 1.2},
                      OrderCase{MeshKind::dual, "linear_upwind", 8, 16, 1.9, 2.3}));

} // namespace
} // namespace vtank::fv::test

namespace vtank::fv::test {
namespace {

// 2-D case (one cell thick, front/back "empty"): φ independent of z, u in the plane.
TEST(MmsOrder2d, CentralOnDistortedQuadsWithEmptyPatches) {
  Manufactured ms;
  ms.c = 0.0;
  ms.u = Vec3(1.0, 0.5, 0.0);
  auto mesh_2d = [](Index n) {
    return mesh::distort_mesh(mesh::box_mesh(Vec3::Zero(), Vec3(1.0, 1.0, 0.1), {n, n, 1},
                                             mesh::CellKind::hexahedra, {1.0, 1.0, 1.0}, true),
                              0.15, 99u);
  };
  const auto coarse = solve_mms(mesh_2d(16), "central", ms);
  const auto fine = solve_mms(mesh_2d(32), "central", ms);
  // h from the cell area: the cube root of the volume would mix in the fixed thickness.
  const double p = std::log(coarse.error / fine.error) / std::log(2.0);
  std::printf("[mms] 2-D distorted central L2 %.3e -> %.3e order %.3f\n", coarse.error, fine.error,
              p);
  EXPECT_GE(p, 1.9);
  EXPECT_LE(p, 2.5);
}

} // namespace
} // namespace vtank::fv::test
