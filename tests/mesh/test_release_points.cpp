// PolyMesh::release_points(): the point lists go, the geometry and topology stay bit-identical,
// and any later use of the points is refused with a RunError (never a crash or stale data).
#include "vtank/core/error.hpp"
#include "vtank/mesh/block_mesh.hpp"

#include <gtest/gtest.h>

namespace vtank::mesh {
namespace {

TEST(ReleasePoints, KeepsGeometryAndTopologyAndRefusesPointAccess) {
  const auto full = distort_mesh(box_mesh(Vec3::Zero(), Vec3(2.0, 1.0, 1.0), {4, 3, 2}), 0.1, 3u);
  PolyMesh m = full;
  ASSERT_TRUE(m.has_points());
  m.release_points();
  EXPECT_FALSE(m.has_points());
  EXPECT_EQ(m.n_points(), full.n_points());
  EXPECT_EQ(m.n_cells(), full.n_cells());
  EXPECT_EQ(m.owners(), full.owners());
  EXPECT_EQ(m.neighbours(), full.neighbours());
  EXPECT_EQ(m.face_centres(), full.face_centres());
  EXPECT_EQ(m.face_areas(), full.face_areas());
  EXPECT_EQ(m.cell_centres(), full.cell_centres());
  EXPECT_EQ(m.cell_volumes(), full.cell_volumes());
  ASSERT_EQ(m.patches().size(), full.patches().size());
  for (Index c = 0; c < m.n_cells(); ++c) {
    const auto a = m.cell_faces(c), b = full.cell_faces(c); // rebuilt from the topology
    ASSERT_TRUE(std::equal(a.begin(), a.end(), b.begin(), b.end())) << "cell " << c;
  }
  EXPECT_THROW((void)m.points(), RunError);
  EXPECT_THROW((void)m.point(0), RunError);
  EXPECT_THROW((void)m.face_points(0), RunError);
  EXPECT_THROW((void)m.face_point_offsets(), RunError);
  EXPECT_THROW((void)m.face_point_list(), RunError);
  // A mesh built from a released one would have no points to build from: refused, too.
  EXPECT_THROW((void)distort_mesh(m, 0.1, 3u), RunError);
}

} // namespace
} // namespace vtank::mesh
