// OpenFOAM polyMesh import against OpenFOAM's own figures (checkMesh, surfaceFieldValue) stored
// with the meshes in data/meshes/<case>/checkmesh.json.
#include "vtank/core/error.hpp"
#include "vtank/mesh/block_mesh.hpp"
#include "vtank/mesh/foam_mesh.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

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
