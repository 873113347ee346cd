// Gmsh MSH 4.1 import/export: files written by Gmsh 4.8.4 (data/meshes/gmsh/), round trips,
// and clear errors for truncated or unsupported files.
#include "vtank/core/error.hpp"
#include "vtank/mesh/block_mesh.hpp"
#include "vtank/mesh/gmsh_mesh.hpp"
#include "vtank/mesh/mesh_quality.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

namespace vtank::mesh {
namespace {

const std::string kData = std::string(VTANK_SOURCE_DIR) + "/data/meshes/";

std::string error_of(const std::function<void()> &f) {
  try {
    f();
  } catch (const InputError &e) {
    return e.what();
  }
  return "no error";
}

double total_volume(const PolyMesh &m) {
  double v = 0.0;
  for (Index c = 0; c < m.n_cells(); ++c) {
    v += m.cell_volume(c);
  }
  return v;
}

TEST(Gmsh, FilesWrittenByGmshMatchItsMeshVolume) {
  std::ifstream in(kData + "gmsh/reference.json");
  const auto ref = nlohmann::json::parse(in);
  for (const char *name : {"box_ascii.msh", "box_binary.msh", "hole.msh"}) {
    SCOPED_TRACE(name);
    const auto &r = ref[name];
    const PolyMesh m = read_mesh(kData + "gmsh/" + name);
    const auto q = check_mesh_quality(m);
    EXPECT_TRUE(q.ok()) << format_quality_report(q);
    EXPECT_NEAR(total_volume(m), r["volume"].get<double>(), 1e-14);
    EXPECT_EQ(q.n_tetrahedra, r.value("tetrahedra", 0));
    EXPECT_EQ(q.n_hexahedra, r.value("hexahedra", 0));
    EXPECT_EQ(q.n_prisms, r.value("prisms", 0));
    EXPECT_EQ(m.find_patch("defaultFaces"), -1);
    for (const auto &[patch, expected] : r["patches"].items()) {
      const Index p = m.find_patch(patch);
      ASSERT_GE(p, 0) << patch;
      const auto &pp = m.patches()[static_cast<std::size_t>(p)];
      EXPECT_EQ(pp.size, expected[0].get<Index>()) << patch;
      if (!expected[1].is_null()) {
        double a = 0.0;
        for (Index f = pp.start; f < pp.end(); ++f) {
          a += m.face_area_magnitude(f);
        }
        EXPECT_NEAR(a, expected[1].get<double>(), 1e-13) << patch;
      }
    }
    ASSERT_EQ(m.cell_zones().size(), 1U);
    EXPECT_EQ(m.cell_zones()[0].name, "fluid");
    EXPECT_EQ(m.cell_zones()[0].items.size(), static_cast<std::size_t>(m.n_cells()));
  }
  const PolyMesh hole = read_mesh(kData + "gmsh/hole.msh");
  EXPECT_EQ(hole.patches()[static_cast<std::size_t>(hole.find_patch("frontAndBack"))].type,
            "empty");
  EXPECT_EQ(hole.patches()[static_cast<std::size_t>(hole.find_patch("cylinderWall"))].type, "wall");
}

TEST(Gmsh, RoundTripOfEveryCellKindIsExact) {
  for (const CellKind kind : {CellKind::hexahedra, CellKind::prisms, CellKind::tetrahedra}) {
    const PolyMesh m =
        distort_mesh(box_mesh(Vec3(0, 0, 0), Vec3(1, 2, 1), {3, 2, 2}, kind), 0.2, 4);
    const auto file = std::filesystem::temp_directory_path() / "vtank_roundtrip.msh";
    write_gmsh(m, file.string());
    const PolyMesh r = read_gmsh(file.string());
    ASSERT_EQ(r.n_cells(), m.n_cells());
    ASSERT_EQ(r.n_faces(), m.n_faces());
    ASSERT_EQ(r.patches().size(), m.patches().size());
    EXPECT_NEAR(total_volume(r), 2.0, 1e-14);
    for (std::size_t p = 0; p < m.patches().size(); ++p) {
      EXPECT_EQ(r.patches()[p].name, m.patches()[p].name);
      EXPECT_EQ(r.patches()[p].size, m.patches()[p].size);
    }
    for (Index c = 0; c < m.n_cells(); ++c) {
      EXPECT_NEAR(r.cell_volume(c), m.cell_volume(c), 1e-15);
    }
    std::filesystem::remove(file);
  }
}

TEST(Gmsh, InvertedElementsAreReordered) {
  // One tetrahedron numbered inside out.
  const std::string text = "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n"
                           "$Nodes\n1 4 1 4\n3 1 0 4\n1\n2\n3\n4\n"
                           "0 0 0\n0 1 0\n1 0 0\n0 0 1\n$EndNodes\n"
                           "$Elements\n1 1 1 1\n3 1 4 1\n1 1 2 3 4\n$EndElements\n";
  const PolyMesh m = parse_gmsh(text, "inline.msh");
  ASSERT_EQ(m.n_cells(), 1);
  EXPECT_NEAR(m.cell_volume(0), 1.0 / 6.0, 1e-15);
  EXPECT_EQ(m.patches().front().name, "defaultFaces");
  EXPECT_EQ(m.patches().front().size, 4);
}

TEST(Gmsh, TruncatedFileNamesTheSection) {
  const std::string text = "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n"
                           "$Nodes\n1 4 1 4\n3 1 0 4\n1\n2\n3\n4\n"
                           "0 0 0\n0 1 0\n1 0 0\n0 0 1\n$EndNodes\n"
                           "$Elements\n1 1 1 1\n3 1 4 1\n1 1 2";
  EXPECT_EQ(error_of([&] { (void)parse_gmsh(text, "cut.msh"); }),
            "cut.msh:19: unexpected end of file (in $Elements)");
  EXPECT_EQ(
      error_of([&] { (void)parse_gmsh("$MeshFormat\n2.2 0 8\n$EndMeshFormat\n", "old.msh"); }),
      "old.msh:2: MSH version 2.2 is not supported (need 4.1; in Gmsh: -format msh41 or "
      "Mesh.MshFileVersion = 4.1) (in $MeshFormat)");
  EXPECT_EQ(error_of([&] { (void)parse_gmsh(text.substr(0, 75), "short.msh"); }),
            "short.msh:12: unexpected end of file (in $Nodes)");
}

TEST(Gmsh, TruncatedBinaryFileIsReported) {
  const std::string file = kData + "gmsh/box_binary.msh";
  if (!std::filesystem::exists(file)) {
    GTEST_SKIP() << "no " << file;
  }
  std::ifstream in(file, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string bytes = ss.str();
  const std::string msg =
      error_of([&] { (void)parse_gmsh(bytes.substr(0, bytes.size() - 200), "cut.msh"); });
  EXPECT_NE(msg.find("cut.msh: unexpected end of file (binary data truncated) (in $Elements)"),
            std::string::npos)
      << msg;
}

} // namespace
} // namespace vtank::mesh
