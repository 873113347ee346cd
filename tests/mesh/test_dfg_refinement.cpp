// DFG cylinder channel with refinement factors (mesh::DfgRefinement): the default factors give the
// level's mesh exactly, the counts follow the stated formula, the geometry stays exact (polygon,
// volume) and the mesh stays valid and smooth; bad factors are input errors.
#include "vtank/core/error.hpp"
#include "vtank/mesh/dfg_mesh.hpp"
#include "vtank/mesh/mesh_quality.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

namespace vtank::mesh {
namespace {

using G = DfgGeometry;

TEST(DfgRefinement, DefaultFactorsGiveTheLevelMeshPointForPoint) {
  for (int level = 0; level <= 1; ++level) {
    const PolyMesh a = dfg_cylinder_2d(level);
    const PolyMesh b = dfg_cylinder_2d(level, DfgRefinement{});
    EXPECT_EQ(dfg_cylinder_2d_cells(level, DfgRefinement{}), dfg_cylinder_2d_cells(level));
    ASSERT_EQ(a.n_points(), b.n_points());
    ASSERT_EQ(a.n_cells(), b.n_cells());
    for (Index i = 0; i < a.n_points(); ++i) {
      ASSERT_EQ(a.point(i), b.point(i)) << "point " << i;
    }
  }
}

TEST(DfgRefinement, CountsFollowTheFactorsAndTheGeometryStaysExact) {
  const double r = 0.5 * G::diameter, depth = 0.1;
  const DfgRefinement cases[] = {{2.0, 1.0, 1.0}, {1.0, 2.0, 1.0}, {1.0, 1.0, 2.0}, {1.5, 0.5, 3}};
  for (const auto &f : cases) {
    const PolyMesh m = dfg_cylinder_2d(1, f, depth);
    const Index n = 16;
    const auto round = [](double x) { return static_cast<Index>(std::lround(x)); };
    const Index a = round(f.around * n), rr = round(f.radial * n), w = round(f.wake * 4 * n),
                b = n / 2;
    const Index expected = 4 * a * rr + (b + w) * (2 * b + a) + 2 * a * b;
    EXPECT_EQ(m.n_cells(), expected);
    EXPECT_EQ(dfg_cylinder_2d_cells(1, f), expected);
    // 4a faces on the cylinder: the inscribed polygon with 4a sides, and the channel's volume
    // less that polygon
    const auto &cyl = m.patches()[static_cast<std::size_t>(m.find_patch("cylinder"))];
    EXPECT_EQ(cyl.size, 4 * a);
    const double sides = 4.0 * static_cast<double>(a);
    const double hole = 0.5 * sides * r * r * std::sin(2 * std::numbers::pi / sides);
    const double volume = std::accumulate(m.cell_volumes().begin(), m.cell_volumes().end(), 0.0);
    EXPECT_NEAR(volume, (G::length * G::height - hole) * depth, 1e-13); // round-off of the sum
    const auto q = check_mesh_quality(m);
    EXPECT_TRUE(q.ok()) << format_quality_report(q);
    EXPECT_LT(q.max_non_orthogonality_deg, 45.0);
    double jump = 1;
    for (Index fc = 0; fc < m.n_internal_faces(); ++fc) {
      const double va = m.cell_volume(m.owner(fc)), vb = m.cell_volume(m.neighbour(fc));
      jump = std::max(jump, std::max(va / vb, vb / va));
    }
    EXPECT_LT(jump, 2.5) << f.around << " " << f.radial << " " << f.wake;
  }
}

TEST(DfgRefinement, WakeFactorRefinesTheNearWakeStreamwise) {
  // Streamwise size of the cell just behind the cylinder's square on the centre row (y = 0.2)
  // and of the cell at x ≈ 1 m: the wake factor 2 keeps the first and shrinks the one at x = 1.
  const auto sizes = [](const PolyMesh &m) {
    double first = 1e9, at1 = 1e9, d_first = 1e9, d_at1 = 1e9;
    for (Index c = 0; c < m.n_cells(); ++c) {
      const Vec3 x = m.cell_centre(c);
      if (std::abs(x.y() - G::centre_y) > 0.01 || x.x() < 0.3)
        continue;
      const double h = m.cell_volume(c) / 0.1 / (0.2 / 16.0); // over the row height at level 1
      if (x.x() - 0.3 < d_first) {
        d_first = x.x() - 0.3;
        first = h;
      }
      if (std::abs(x.x() - 1.0) < d_at1) {
        d_at1 = std::abs(x.x() - 1.0);
        at1 = h;
      }
    }
    return std::pair{first, at1};
  };
  const auto [f1, x1] = sizes(dfg_cylinder_2d(1));
  const auto [f2, x2] = sizes(dfg_cylinder_2d(1, DfgRefinement{1.0, 1.0, 2.0}));
  EXPECT_NEAR(f2 / f1, 1.0, 0.02);
  EXPECT_LT(x2 / x1, 0.7);
}

TEST(DfgRefinement, BadFactorsAreInputErrors) {
  EXPECT_THROW((void)dfg_cylinder_2d(0, DfgRefinement{0.0, 1.0, 1.0}), InputError);
  EXPECT_THROW((void)dfg_cylinder_2d(0, DfgRefinement{1.0, -1.0, 1.0}), InputError);
  EXPECT_THROW((void)dfg_cylinder_2d(0, DfgRefinement{1.0, 1.0, 17.0}), InputError);
  EXPECT_THROW((void)dfg_cylinder_2d(0, DfgRefinement{0.1, 1.0, 1.0}), InputError); // 1 cell
  EXPECT_THROW((void)dfg_cylinder_2d_cells(0, DfgRefinement{1.0, std::nan(""), 1.0}), InputError);
}

} // namespace
} // namespace vtank::mesh
