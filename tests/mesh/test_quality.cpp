// Quality measures against OpenFOAM checkMesh on the same meshes, and bad-mesh errors.
#include "vtank/mesh/block_mesh.hpp"
#include "vtank/mesh/foam_mesh.hpp"
#include "vtank/mesh/mesh_quality.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>

namespace vtank::mesh {
namespace {

const std::string kData = std::string(VTANK_SOURCE_DIR) + "/data/meshes/";

TEST(MeshQuality, PitzDailyFiguresMatchCheckMesh) {
  std::ifstream in(kData + "pitzDaily/checkmesh.json");
  const auto ref = nlohmann::json::parse(in);
  const auto r = check_mesh_quality(read_foam_mesh(kData + "pitzDaily"));
  EXPECT_TRUE(r.ok()) << format_quality_report(r);
  EXPECT_EQ(r.n_hexahedra, 12225);
  EXPECT_EQ(r.n_empty_directions, 1);
  // checkMesh prints 15 digits; the definitions are the same, so agreement is to round-off.
  EXPECT_NEAR(r.max_non_orthogonality_deg, ref["max_non_orthogonality_deg"].get<double>(), 1e-9);
  EXPECT_NEAR(r.average_non_orthogonality_deg, ref["average_non_orthogonality_deg"].get<double>(),
              1e-9);
  EXPECT_NEAR(r.max_skewness, ref["max_skewness"].get<double>(), 1e-9);
  EXPECT_NEAR(r.max_aspect_ratio, ref["max_aspect_ratio"].get<double>(), 1e-9);
  EXPECT_NEAR(r.min_volume, ref["min_volume"].get<double>(), 1e-22);
}

TEST(MeshQuality, CavityIsOrthogonalWithUnitAspectRatio) {
  const auto r = check_mesh_quality(read_foam_mesh(kData + "cavity"));
  EXPECT_TRUE(r.ok());
  EXPECT_LT(r.max_non_orthogonality_deg, 1e-6);
  EXPECT_NEAR(r.max_aspect_ratio, 1.0, 1e-12);
  EXPECT_LT(r.max_skewness, 1e-12);
  EXPECT_LT(r.max_face_warp_deg, 1e-6);
}

TEST(MeshQuality, InvertedCellIsNamed) {
  // Two cells [0,1] and [1,2] in x; pushing the shared face to x = 2.5 turns cell 1 inside out.
  const PolyMesh m = box_mesh(Vec3(0, 0, 0), Vec3(2, 1, 1), {2, 1, 1});
  std::vector<Vec3> pts = m.points();
  for (auto &x : pts) {
    if (std::abs(x.x() - 1.0) < 1e-12) {
      x.x() = 2.5;
    }
  }
  const auto r = check_mesh_quality(with_points(m, pts));
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.errors.front(),
            "cell 1 at (2.25 0.5 0.5) has negative volume -0.500000 m^3 (inverted or degenerate "
            "cell)")
      << format_quality_report(r);
  EXPECT_NE(format_quality_report(r).find("error: face 0 at (2.5 0.5 0.5): inverted pyramid on "
                                          "neighbour cell 1"),
            std::string::npos)
      << format_quality_report(r);
}

TEST(MeshQuality, DuplicateFaceIsNamed) {
  // Two single-hex cells glued through two faces with the same points (one should be internal).
  const PolyMesh one = box_mesh(Vec3(0, 0, 0), Vec3(1, 1, 1), {1, 1, 1});
  std::vector<Index> offsets = one.face_point_offsets();
  std::vector<Index> points = one.face_point_list();
  std::vector<Index> owner = one.owners();
  // Append a copy of face 0 to the last patch.
  const auto f0 = one.face_points(0);
  points.insert(points.end(), f0.begin(), f0.end());
  offsets.push_back(static_cast<Index>(points.size()));
  owner.push_back(0);
  auto patches = one.patches();
  patches.back().size += 1;
  const PolyMesh bad(one.points(), offsets, points, owner, {}, patches, 1);
  const auto r = check_mesh_quality(bad);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(std::find_if(r.errors.begin(), r.errors.end(),
                         [](const std::string &e) {
                           return e.rfind("faces 0 and 6 at ", 0) == 0 &&
                                  e.find("duplicate face") != std::string::npos;
                         }),
            r.errors.end())
      << format_quality_report(r);
  // The extra face also leaves the cell open.
  const auto text = format_quality_report(r);
  EXPECT_NE(text.find("error: cell 0 at "), std::string::npos) << text;
  EXPECT_NE(text.find(" is open: "), std::string::npos) << text;
}

TEST(MeshQuality, DistortedMeshesStayWithinTargets) {
  const auto r =
      check_mesh_quality(distort_mesh(box_mesh(Vec3(0, 0, 0), Vec3(1, 1, 1), {8, 8, 8}), 0.2, 9));
  EXPECT_TRUE(r.ok());
  EXPECT_GT(r.max_non_orthogonality_deg, 5.0);
  EXPECT_LT(r.max_non_orthogonality_deg, 50.0);
  EXPECT_GT(r.max_face_warp_deg, 1.0);
}

} // namespace
} // namespace vtank::mesh
