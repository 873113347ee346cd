// OpenFOAM polyMesh import against OpenFOAM's own figures (checkMesh, surfaceFieldValue) stored
// with the meshes in data/meshes/<case>/checkmesh.json.
#include "vtank/core/error.hpp"
#include "vtank/mesh/block_mesh.hpp"
#include "vtank/mesh/foam_mesh.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>

namespace vtank::mesh {
namespace {

const std::string kData = std::string(VTANK_SOURCE_DIR) + "/data/meshes/";

nlohmann::json reference(const std::string &name) {
  std::ifstream in(kData + name + "/checkmesh.json");
  return nlohmann::json::parse(in);
}

double patch_area(const PolyMesh &m, const std::string &name) {
  const Index p = m.find_patch(name);
  EXPECT_GE(p, 0) << name;
  double a = 0.0;
  for (Index f = m.patches()[static_cast<std::size_t>(p)].start;
       f < m.patches()[static_cast<std::size_t>(p)].end(); ++f) {
    a += m.face_area_magnitude(f);
  }
  return a;
}

double total_volume(const PolyMesh &m) {
  double v = 0.0;
  for (Index c = 0; c < m.n_cells(); ++c) {
    v += m.cell_volume(c);
  }
  return v;
}

void expect_matches_checkmesh(const PolyMesh &m, const nlohmann::json &ref) {
  EXPECT_EQ(m.n_points(), ref["points"].get<Index>());
  EXPECT_EQ(m.n_faces(), ref["faces"].get<Index>());
  EXPECT_EQ(m.n_internal_faces(), ref["internal_faces"].get<Index>());
  EXPECT_EQ(m.n_cells(), ref["cells"].get<Index>());
  const double volume = ref["total_volume"].get<double>();
  // checkMesh prints 15 significant digits.
  EXPECT_NEAR(total_volume(m), volume, 1e-13 * volume);
  if (ref.contains("patch_areas")) {
    for (const auto &[name, area] : ref["patch_areas"].items()) {
      EXPECT_NEAR(patch_area(m, name), area.get<double>(), 1e-13 * area.get<double>()) << name;
    }
  }
  if (ref.contains("patch_sizes")) {
    for (const auto &[name, size] : ref["patch_sizes"].items()) {
      const Index p = m.find_patch(name);
      ASSERT_GE(p, 0) << name;
      EXPECT_EQ(m.patches()[static_cast<std::size_t>(p)].size, size.get<Index>()) << name;
    }
  }
}

TEST(FoamMesh, AsciiCavityMatchesCheckMesh) {
  const PolyMesh m = read_foam_mesh(kData + "cavity");
  expect_matches_checkmesh(m, reference("cavity"));
  EXPECT_EQ(m.patches()[2].type, "empty");
  EXPECT_EQ(m.patches()[0].type, "wall");
}

TEST(FoamMesh, BinaryGzippedPitzDailyMatchesCheckMesh) {
  const PolyMesh m = read_foam_mesh(kData + "pitzDaily");
  expect_matches_checkmesh(m, reference("pitzDaily"));
  double vmin = 1e300;
  double vmax = 0.0;
  for (Index c = 0; c < m.n_cells(); ++c) {
    vmin = std::min(vmin, m.cell_volume(c));
    vmax = std::max(vmax, m.cell_volume(c));
  }
  const auto ref = reference("pitzDaily");
  EXPECT_NEAR(vmin, ref["min_volume"].get<double>(), 1e-13 * vmin);
  EXPECT_NEAR(vmax, ref["max_volume"].get<double>(), 1e-13 * vmax);
}

TEST(FoamMesh, BinaryCavityWithZonesMatchesCheckMesh) {
  const PolyMesh m = read_foam_mesh(kData + "cavityZones/constant/polyMesh");
  const auto ref = reference("cavityZones");
  expect_matches_checkmesh(m, ref);
  ASSERT_EQ(m.cell_zones().size(), 1U);
  EXPECT_EQ(m.cell_zones()[0].name, "lidZone");
  EXPECT_EQ(m.cell_zones()[0].items.size(), 100U);
  double v = 0.0;
  for (Index c : m.cell_zones()[0].items) {
    v += m.cell_volume(c);
  }
  EXPECT_NEAR(v, ref["cell_zones"]["lidZone"]["volume"].get<double>(), 1e-18);
  ASSERT_EQ(m.face_zones().size(), 1U);
  EXPECT_EQ(m.face_zones()[0].name, "midZone");
  EXPECT_EQ(m.face_zones()[0].items.size(), 20U);
  EXPECT_EQ(m.face_zones()[0].flip.size(), 20U);
  for (Index f : m.face_zones()[0].items) {
    EXPECT_NEAR(m.face_centre(f).x(), 0.05, 1e-15);
  }
}

TEST(FoamMesh, WriteThenReadRoundTripsExactly) {
  const PolyMesh m = distort_mesh(box_mesh(Vec3(0, 0, 0), Vec3(1, 2, 3), {3, 4, 2}), 0.2, 1);
  const auto dir = std::filesystem::temp_directory_path() / "vtank_foam_roundtrip";
  std::filesystem::remove_all(dir);
  write_foam_mesh(m, (dir / "constant" / "polyMesh").string());
  const PolyMesh r = read_foam_mesh(dir.string());
  ASSERT_EQ(r.n_cells(), m.n_cells());
  ASSERT_EQ(r.n_faces(), m.n_faces());
  for (Index p = 0; p < m.n_points(); ++p) {
    EXPECT_EQ(r.point(p), m.point(p));
  }
  for (Index c = 0; c < m.n_cells(); ++c) {
    EXPECT_EQ(r.cell_volume(c), m.cell_volume(c));
  }
  EXPECT_EQ(r.patches().size(), m.patches().size());
  std::filesystem::remove_all(dir);
}

std::string error_of(const std::function<void()> &f) {
  try {
    f();
  } catch (const InputError &e) {
    return e.what();
  }
  return "no error";
}

TEST(FoamMesh, UnorderedInternalFacesAreRenumbered) {
  // Internal faces in reverse order and every second one turned round (owner > neighbour), as
  // meshes from other tools may come; a face zone on face 0 follows its face.
  PolyMesh m = distort_mesh(box_mesh(Vec3(0, 0, 0), Vec3(1, 1, 1), {3, 3, 2}), 0.2, 5);
  m.set_face_zones({Zone{"z", {0}, {0}}});
  const auto dir = std::filesystem::temp_directory_path() / "vtank_foam_unordered";
  std::filesystem::remove_all(dir);
  const auto poly = dir / "constant" / "polyMesh";
  write_foam_mesh(m, poly.string());
  const Index ni = m.n_internal_faces();
  std::vector<Index> order;
  for (Index f = ni - 1; f >= 0; --f) {
    order.push_back(f);
  }
  for (Index f = ni; f < m.n_faces(); ++f) {
    order.push_back(f);
  }
  auto header = [](std::ofstream &out, const char *cls) {
    out << "FoamFile { version 2.0; format ascii; class " << cls << "; }\n";
  };
  std::ofstream faces(poly / "faces");
  std::ofstream owner(poly / "owner");
  std::ofstream neighbour(poly / "neighbour");
  header(faces, "faceList");
  header(owner, "labelList");
  header(neighbour, "labelList");
  faces << m.n_faces() << "(\n";
  owner << m.n_faces() << "(\n";
  neighbour << ni << "(\n";
  Index new_index_of_zero = -1;
  for (std::size_t k = 0; k < order.size(); ++k) {
    const Index f = order[k];
    const bool turn = f < ni && k % 2 == 1;
    auto pts = m.face_points(f);
    std::vector<Index> v(pts.begin(), pts.end());
    if (turn) {
      std::reverse(v.begin(), v.end());
    }
    faces << v.size() << "(";
    for (Index p : v) {
      faces << p << " ";
    }
    faces << ")\n";
    owner << (turn ? m.neighbour(f) : m.owner(f)) << "\n";
    if (f < ni) {
      neighbour << (turn ? m.owner(f) : m.neighbour(f)) << "\n";
    }
    if (f == 0) {
      new_index_of_zero = static_cast<Index>(k);
    }
  }
  faces << ")\n";
  owner << ")\n";
  neighbour << ")\n";
  faces.close();
  owner.close();
  neighbour.close();
  {
    std::ofstream zones(poly / "faceZones");
    header(zones, "regIOobject");
    zones << "1(z { type faceZone; faceLabels List<label> 1(" << new_index_of_zero
          << "); flipMap List<bool> 1(0); })\n";
  }
  const PolyMesh r = read_foam_mesh(dir.string());
  ASSERT_EQ(r.n_internal_faces(), ni);
  for (Index c = 0; c < m.n_cells(); ++c) {
    EXPECT_NEAR(r.cell_volume(c), m.cell_volume(c), 1e-15);
  }
  for (Index f = 0; f < ni; ++f) {
    EXPECT_EQ(r.owner(f), m.owner(f));
    EXPECT_EQ(r.neighbour(f), m.neighbour(f));
  }
  ASSERT_EQ(r.face_zones().size(), 1U);
  EXPECT_EQ(r.face_zones()[0].items[0], 0);
  // Face 0 went to the end of the reversed list (index ni - 1): turned if ni - 1 is odd.
  EXPECT_EQ(r.face_zones()[0].flip[0], (ni - 1) % 2 == 1 ? 1 : 0);
  std::filesystem::remove_all(dir);
}

TEST(FoamMesh, MissingBoundaryFileIsNamed) {
  const auto dir = std::filesystem::temp_directory_path() / "vtank_foam_noboundary";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  for (const char *f : {"points", "faces", "owner", "neighbour"}) {
    std::filesystem::copy_file(kData + "cavity/constant/polyMesh/" + f, dir / f);
  }
  EXPECT_EQ(error_of([&] { (void)read_foam_mesh(dir.string()); }),
            (dir / "boundary").string() + ": missing OpenFOAM boundary file");
  std::filesystem::remove_all(dir);
}

TEST(FoamMesh, NonCaseDirectoryIsRejected) {
  EXPECT_EQ(error_of([&] { (void)read_foam_mesh(kData); }),
            kData + ": not an OpenFOAM case: no constant/polyMesh/faces file");
  EXPECT_EQ(error_of([&] { (void)read_foam_mesh("/nonexistent/case"); }),
            "/nonexistent/case: no such file or directory");
}

TEST(FoamMesh, TruncatedBinaryListIsReported) {
  const auto dir = std::filesystem::temp_directory_path() / "vtank_foam_truncated";
  std::filesystem::remove_all(dir);
  std::filesystem::copy(kData + "cavityZones/constant/polyMesh", dir);
  const auto points = dir / "points";
  std::filesystem::resize_file(points, std::filesystem::file_size(points) / 2);
  const std::string msg = error_of([&] { (void)read_foam_mesh(dir.string()); });
  EXPECT_NE(msg.find(points.string() + ":"), std::string::npos) << msg;
  EXPECT_NE(msg.find("binary data truncated"), std::string::npos) << msg;
  std::filesystem::remove_all(dir);
}

} // namespace
} // namespace vtank::mesh
