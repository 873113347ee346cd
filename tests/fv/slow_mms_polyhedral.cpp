// Observed order of steady convection–diffusion (tests/fv/mms.hpp) on the split-hex checkerboard
// polyhedra with hanging faces, by gradient scheme: the line PN of each coarse–fine face misses
// the face centre by h/6 per tangential direction, so plain Gauss linear gradients are O(1) wrong
// there (test_gradient.cpp) and the deferred corrections that use them (gradient-corrected
// central, linear upwind, non-orthogonal correction) lose all order (measured 0.4 and −0.05 from
// 8 → 16 → 32 on the 2-D slab). The skewness-corrected Gauss gradient and least squares keep
// ≥ 1.9. Label `slow`: about 3 s in Release.
#include "mms.hpp"

namespace vtank::fv::test {
namespace {

/// One cell thick checkerboard (2-D, empty front and back) on [0, 1]², n coarse cells a side.
mesh::PolyMesh slab(Index n) {
  const auto m = mesh::checkerboard_polyhedral_slab(Vec3::Zero(), Vec3(1.0, 1.0, 0.1), {n, n});
  std::vector<mesh::Patch> patches = m.patches();
  for (auto &p : patches)
    if (p.name == "zmin" || p.name == "zmax")
      p.type = "empty";
  return {m.points(),     m.face_point_offsets(), m.face_point_list(), m.owners(),
          m.neighbours(), std::move(patches),     m.n_cells()};
}

struct PolyCase {
  const char *scheme, *gradient;
  double min_order;
};

void PrintTo(const PolyCase &c, std::ostream *os) { *os << c.scheme << "/" << c.gradient; }

class MmsPolyhedralSlow : public ::testing::TestWithParam<PolyCase> {};

// 2-D slab, n = 8 → 16 (h ratio 2 in the plane: 192 → 768 cells).
TEST_P(MmsPolyhedralSlow, Slab2dOrder) {
  const auto &c = GetParam();
  Manufactured ms;
  ms.c = 0.0;
  ms.u = Vec3(1.0, 0.5, 0.0);
  const auto coarse = solve_mms(slab(8), c.scheme, ms, nullptr, c.gradient);
  const auto fine = solve_mms(slab(16), c.scheme, ms, nullptr, c.gradient);
  const double p = std::log2(coarse.error / fine.error);
  std::printf("[mms] polyhedral slab %-13s %-20s L2 %.3e -> %.3e order %.3f\n", c.scheme,
              c.gradient, coarse.error, fine.error, p);
  EXPECT_GE(p, c.min_order);
  EXPECT_LE(p, 2.6);
  EXPECT_LT(fine.outer_iterations, 300);
}

// 3-D checkerboard (24-face polyhedra), n = 3 → 6.
TEST_P(MmsPolyhedralSlow, Box3dOrder) {
  const auto &c = GetParam();
  const auto coarse =
      solve_mms(unit_cube(MeshKind::polyhedral, 3), c.scheme, {}, nullptr, c.gradient);
  const auto fine =
      solve_mms(unit_cube(MeshKind::polyhedral, 6), c.scheme, {}, nullptr, c.gradient);
  const double p = order(coarse, fine);
  std::printf("[mms] polyhedral box  %-13s %-20s L2 %.3e -> %.3e order %.3f\n", c.scheme,
              c.gradient, coarse.error, fine.error, p);
  EXPECT_GE(p, c.min_order);
  EXPECT_LE(p, 2.6);
  EXPECT_LT(fine.outer_iterations, 300);
}

INSTANTIATE_TEST_SUITE_P(FvSlow, MmsPolyhedralSlow,
                         ::testing::Values(PolyCase{"central", "gauss_skew_corrected", 1.9},
                                           PolyCase{"linear_upwind", "gauss_skew_corrected", 1.9},
                                           PolyCase{"central", "least_squares", 1.9},
                                           PolyCase{"linear_upwind", "least_squares", 1.9}));

} // namespace
} // namespace vtank::fv::test
