// Geometry invariants of PolyMesh: volumes add up to the domain, every closed cell's outward
// area vectors sum to zero, centroids and patch areas are exact for planar geometry; a new patch
// list leaves the faces and the geometry as they were.
#include "vtank/core/error.hpp"
#include "vtank/mesh/block_mesh.hpp"
#include "vtank/mesh/poly_mesh.hpp"
#include "vtank/mesh/polyhedral_mesh.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace vtank::mesh {
namespace {

double total_volume(const PolyMesh &m) {
  double v = 0.0;
  for (Index c = 0; c < m.n_cells(); ++c) {
    v += m.cell_volume(c);
  }
  return v;
}

// Largest |Σ_f ±S_f| over all cells, relative to the cell's total face area.
double max_closure_error(const PolyMesh &m) {
  double worst = 0.0;
  for (Index c = 0; c < m.n_cells(); ++c) {
    Vec3 sum = Vec3::Zero();
    double area = 0.0;
    for (Index f : m.cell_faces(c)) {
      sum += (m.owner(f) == c ? 1.0 : -1.0) * m.face_area(f);
      area += m.face_area_magnitude(f);
    }
    worst = std::max(worst, sum.norm() / area);
  }
  return worst;
}

double patch_area(const PolyMesh &m, const std::string &name) {
  const auto &p = m.patches()[static_cast<std::size_t>(m.find_patch(name))];
  double a = 0.0;
  for (Index f = p.start; f < p.end(); ++f) {
    a += m.face_area_magnitude(f);
  }
  return a;
}

double min_volume(const PolyMesh &m) {
  double v = 1e300;
  for (Index c = 0; c < m.n_cells(); ++c) {
    v = std::min(v, m.cell_volume(c));
  }
  return v;
}

TEST(PolyMeshGeometry, UnitHexHasExactVolumeCentreAndOutwardAreas) {
  const PolyMesh m = box_mesh(Vec3(0, 0, 0), Vec3(1, 2, 3), {1, 1, 1});
  ASSERT_EQ(m.n_cells(), 1);
  ASSERT_EQ(m.n_faces(), 6);
  EXPECT_EQ(m.n_internal_faces(), 0);
  EXPECT_NEAR(m.cell_volume(0), 6.0, 1e-14);
  EXPECT_LT((m.cell_centre(0) - Vec3(0.5, 1.0, 1.5)).norm(), 1e-14);
  const auto &xmax = m.patches()[static_cast<std::size_t>(m.find_patch("xmax"))];
  EXPECT_LT((m.face_area(xmax.start) - Vec3(6, 0, 0)).norm(), 1e-14);
  EXPECT_LT((m.face_centre(xmax.start) - Vec3(1, 1, 1.5)).norm(), 1e-14);
  EXPECT_EQ(m.cell_faces(0).size(), 6U);
}

TEST(PolyMeshGeometry, OpenFoamOrderingOfGeneratedBox) {
  const PolyMesh m = box_mesh(Vec3(0, 0, 0), Vec3(1, 1, 1), {3, 4, 5});
  EXPECT_EQ(m.n_cells(), 60);
  EXPECT_EQ(m.n_internal_faces(), 2 * 4 * 5 + 3 * 3 * 5 + 3 * 4 * 4);
  EXPECT_EQ(m.n_boundary_faces(), 2 * (4 * 5 + 3 * 5 + 3 * 4));
  for (Index f = 0; f < m.n_internal_faces(); ++f) {
    ASSERT_LT(m.owner(f), m.neighbour(f));
    // Area vector points from owner to neighbour.
    EXPECT_GT(m.face_area(f).dot(m.cell_centre(m.neighbour(f)) - m.cell_centre(m.owner(f))), 0);
  }
  for (const auto &p : m.patches()) {
    for (Index f = p.start; f < p.end(); ++f) {
      EXPECT_GT(m.face_area(f).dot(m.face_centre(f) - m.cell_centre(m.owner(f))), 0);
    }
  }
}

struct Case {
  const char *name;
  CellKind kind;
  Index cells_per_hex;
};

class GeneratedBox : public ::testing::TestWithParam<Case> {};

TEST_P(GeneratedBox, VolumesSumToDomainAndCellsAreClosed) {
  const Vec3 lo(-1, 0, 0.5);
  const Vec3 hi(2, 1.5, 1.25);
  const double domain = 3 * 1.5 * 0.75;
  const PolyMesh m = box_mesh(lo, hi, {5, 4, 3}, GetParam().kind, {2.0, 0.5, 1.5});
  EXPECT_EQ(m.n_cells(), 60 * GetParam().cells_per_hex);
  EXPECT_NEAR(total_volume(m), domain, 1e-13 * domain);
  EXPECT_LT(max_closure_error(m), 1e-14);
  EXPECT_GT(min_volume(m), 0.0);
  EXPECT_NEAR(patch_area(m, "xmin"), 1.5 * 0.75, 1e-14);
  EXPECT_NEAR(patch_area(m, "zmax"), 3 * 1.5, 1e-13);
  EXPECT_EQ(m.find_patch("defaultFaces"), -1) << "non-conforming faces between cells";

  // Randomly distorted interior: the boundary stays, so the domain volume is unchanged.
  const PolyMesh d = distort_mesh(m, 0.25, 42);
  double moved = 0.0;
  for (Index p = 0; p < m.n_points(); ++p) {
    moved = std::max(moved, (d.point(p) - m.point(p)).norm());
  }
  EXPECT_GT(moved, 0.01);
  EXPECT_NEAR(total_volume(d), domain, 1e-13 * domain);
  EXPECT_LT(max_closure_error(d), 1e-14);
  EXPECT_GT(min_volume(d), 0.0);
}

INSTANTIATE_TEST_SUITE_P(Kinds, GeneratedBox,
                         ::testing::Values(Case{"hex", CellKind::hexahedra, 1},
                                           Case{"prism", CellKind::prisms, 2},
                                           Case{"tet", CellKind::tetrahedra, 6}),
                         [](const auto &param_info) { return std::string(param_info.param.name); });

TEST(PolyMeshGeometry, CentroidsGiveTheExactFirstMomentWhenFacesArePlanar) {
  // Σ V_c x_c over any subdivision of the unit box is its volume × centroid. Exact for planar
  // faces (graded hexes; distorted tetrahedra); warped faces make the centroid approximate.
  auto moment = [](const PolyMesh &m) {
    Vec3 sum = Vec3::Zero();
    for (Index c = 0; c < m.n_cells(); ++c) {
      sum += m.cell_volume(c) * m.cell_centre(c);
    }
    return sum;
  };
  const Vec3 centre(0.5, 0.5, 0.5);
  const PolyMesh hex =
      box_mesh(Vec3(0, 0, 0), Vec3(1, 1, 1), {3, 4, 5}, CellKind::hexahedra, {3.0, 0.3, 2.0});
  EXPECT_LT((moment(hex) - centre).norm(), 1e-14);
  const PolyMesh tet =
      distort_mesh(box_mesh(Vec3(0, 0, 0), Vec3(1, 1, 1), {3, 3, 3}, CellKind::tetrahedra), 0.3, 7);
  EXPECT_LT((moment(tet) - centre).norm(), 1e-14);
  const PolyMesh warped = distort_mesh(box_mesh(Vec3(0, 0, 0), Vec3(1, 1, 1), {3, 3, 3}), 0.3, 7);
  EXPECT_LT((moment(warped) - centre).norm(), 1e-3); // approximation for warped faces
}

TEST(PolyMeshGeometry, TwoDimensionalChannelHasEmptyFrontAndBack) {
  const PolyMesh m = channel_2d(2.0, 1.0, 10, 8, 3.0, 0.1);
  EXPECT_EQ(m.n_cells(), 80);
  const auto &fb = m.patches()[static_cast<std::size_t>(m.find_patch("frontAndBack"))];
  EXPECT_EQ(fb.type, "empty");
  EXPECT_EQ(fb.size, 160);
  EXPECT_EQ(m.patches()[static_cast<std::size_t>(m.find_patch("topWall"))].type, "wall");
  EXPECT_NEAR(total_volume(m), 0.2, 1e-15);
  EXPECT_NEAR(patch_area(m, "bottomWall"), 0.2, 1e-15);
  // Graded towards both walls: the wall cell is 3 times thinner than the centre cell.
  const double wall = m.cell_volume(0);
  const double centre = m.cell_volume(3 * 10);
  EXPECT_NEAR(centre / wall, 3.0, 1e-12);
  // 2-D distortion keeps every cell a prism in z (front and back points move together).
  const PolyMesh d = distort_mesh(m, 0.3, 3);
  for (Index p = 0; p < d.n_points(); ++p) {
    EXPECT_EQ(d.point(p).z(), m.point(p).z());
  }
  EXPECT_NEAR(total_volume(d), 0.2, 1e-14);
  for (Index f = fb.start; f < fb.end(); ++f) {
    EXPECT_NEAR(std::abs(d.face_area(f).normalized().z()), 1.0, 1e-14);
  }
}

TEST(PolyMeshGeometry, CylinderOGridVolumeIsTheExactPolygonAnnulus) {
  const double r = 0.5;
  const double ro = 5.0;
  const Index n = 32;
  const PolyMesh m = cylinder_o_grid(r, ro, n, 12, 8.0, 0.2, 1, true);
  EXPECT_EQ(m.n_cells(), 32 * 12);
  EXPECT_EQ(m.find_patch("defaultFaces"), -1);
  const double polygon = 0.5 * n * std::sin(2 * std::numbers::pi / n);
  EXPECT_NEAR(total_volume(m), polygon * (ro * ro - r * r) * 0.2, 1e-12);
  EXPECT_NEAR(patch_area(m, "cylinder"), n * 2 * r * std::sin(std::numbers::pi / n) * 0.2, 1e-13);
  EXPECT_LT(max_closure_error(m), 1e-14);
  EXPECT_GT(min_volume(m), 0.0);
  const PolyMesh tets = cylinder_o_grid(r, ro, n, 6, 4.0, 1.0, 3, false, CellKind::tetrahedra);
  EXPECT_EQ(tets.find_patch("defaultFaces"), -1);
  EXPECT_NEAR(total_volume(tets), polygon * (ro * ro - r * r), 1e-11);
  EXPECT_GT(min_volume(tets), 0.0);
}

TEST(PolyMeshGeometry, NacaOGridEnclosesTheFoilPolygon) {
  // Volume = (outer polygon − foil polygon) × span, polygons through the same surface nodes.
  const double t = 0.12;
  const double c = 1.0;
  const double ro = 8.0;
  const Index n = 64;
  const PolyMesh m = naca_o_grid(t, c, ro, n, 16, 20.0, 0.1, 1, true);
  EXPECT_EQ(m.find_patch("defaultFaces"), -1);
  EXPECT_GT(min_volume(m), 0.0);
  EXPECT_LT(max_closure_error(m), 1e-14);
  auto shoelace = [&](auto &&x_of) {
    double a = 0.0;
    for (Index i = 0; i < n; ++i) {
      const Vec3 p = x_of(2 * std::numbers::pi * i / n);
      const Vec3 q = x_of(2 * std::numbers::pi * (i + 1) / n);
      a += 0.5 * (p.x() * q.y() - q.x() * p.y());
    }
    return a;
  };
  const double foil = shoelace([&](double th) {
    const double x = 0.5 * c * (1 + std::cos(th));
    const double y = naca_half_thickness(t, c, x);
    return Vec3(x, std::sin(th) >= 0 ? y : -y, 0);
  });
  const double outer =
      shoelace([&](double th) { return Vec3(0.5 * c + ro * std::cos(th), ro * std::sin(th), 0); });
  EXPECT_NEAR(total_volume(m), (outer - foil) * 0.1, 1e-12);
  // Exact section area 2∫y_t dx = 10 t c² (0.2969·2/3 − 0.1260/2 − 0.3516/3 + 0.2843/4 −
  // 0.1036/5) = 0.68088 t c²; the 64-node polygon is within 0.5 % of it.
  const double exact =
      10 * t * (0.2969 * 2 / 3 - 0.1260 / 2 - 0.3516 / 3 + 0.2843 / 4 - 0.1036 / 5);
  EXPECT_NEAR(foil, exact, exact * 5e-3);
  EXPECT_LT(foil, exact); // inscribed polygon of a convex section
}

TEST(PolyMeshGeometry, CheckerboardPolyhedraAreClosed) {
  const PolyMesh m = checkerboard_polyhedral_box(Vec3(0, 0, 0), Vec3(1, 2, 1), {3, 3, 3});
  // 14 refined cells × 8 + 13 polyhedra.
  EXPECT_EQ(m.n_cells(), 14 * 8 + 13);
  Index polyhedra = 0;
  for (Index c = 0; c < m.n_cells(); ++c) {
    polyhedra += m.cell_faces(c).size() == 24U ? 1 : 0;
  }
  EXPECT_EQ(polyhedra, 13);
  EXPECT_NEAR(total_volume(m), 2.0, 1e-14);
  EXPECT_LT(max_closure_error(m), 1e-14);
  const PolyMesh d = distort_mesh(m, 0.3, 11);
  EXPECT_NEAR(total_volume(d), 2.0, 1e-13);
  EXPECT_LT(max_closure_error(d), 1e-14);
  EXPECT_GT(min_volume(d), 0.0);
}

TEST(PolyMeshGeometry, MedianDualPolyhedraAreClosed) {
  const PolyMesh m = median_dual_box(Vec3(0, 0, 0), Vec3(1, 1, 2), {3, 3, 4});
  EXPECT_EQ(m.n_cells(), 4 * 4 * 5); // one cell per primal point
  EXPECT_NEAR(total_volume(m), 2.0, 1e-13);
  EXPECT_LT(max_closure_error(m), 1e-14);
  EXPECT_GT(min_volume(m), 0.0);
  EXPECT_NEAR(patch_area(m, "zmax"), 1.0, 1e-14);
  const PolyMesh d = distort_mesh(m, 0.2, 5);
  EXPECT_NEAR(total_volume(d), 2.0, 1e-13);
  EXPECT_LT(max_closure_error(d), 1e-14);
  EXPECT_GT(min_volume(d), 0.0);
}

// set_patches merges and renames patches in place: faces, order and geometry stay bit for bit;
// a list that leaves a boundary face out, or overlaps, is an InputError naming the patch.
TEST(PolyMeshGeometry, NewPatchListKeepsFacesAndGeometry) {
  auto m = box_mesh(Vec3::Zero(), Vec3(1.0, 2.0, 0.1), {4, 5, 1}, CellKind::hexahedra,
                    {1.0, 1.0, 1.0}, true);
  const PolyMesh before = m;
  const auto &p = m.patches();
  ASSERT_EQ(p[0].name, "xmin");
  std::vector<Patch> merged{{"walls", "wall", p[0].start, p[0].size + p[1].size + p[2].size, -1},
                            {"lid", "wall", p[3].start, p[3].size, -1},
                            p[4]};
  m.set_patches(merged);
  ASSERT_EQ(m.patches().size(), 3U);
  EXPECT_EQ(m.patches()[0].name, "walls");
  EXPECT_EQ(m.patches()[1].type, "wall");
  EXPECT_EQ(m.find_patch("lid"), 1);
  EXPECT_EQ(m.patch_of_face(before.patches()[1].start), 0);
  EXPECT_EQ(m.owners(), before.owners());
  EXPECT_EQ(m.face_point_list(), before.face_point_list());
  for (Index f = 0; f < m.n_faces(); ++f) {
    EXPECT_EQ(m.face_area(f), before.face_area(f));
    EXPECT_EQ(m.face_centre(f), before.face_centre(f));
  }
  for (Index c = 0; c < m.n_cells(); ++c) {
    EXPECT_EQ(m.cell_volume(c), before.cell_volume(c));
    EXPECT_EQ(m.cell_centre(c), before.cell_centre(c));
  }
  auto gap = merged;
  gap[1].size -= 1; // the last lid face belongs to no patch, frontAndBack starts one early
  try {
    m.set_patches(gap);
    ADD_FAILURE() << "a patch list with a gap was accepted";
  } catch (const InputError &e) {
    EXPECT_NE(std::string(e.what()).find("patch 'frontAndBack' starts at face"), std::string::npos)
        << e.what();
  }
  auto short_list = merged;
  short_list.pop_back();
  EXPECT_THROW(m.set_patches(short_list), InputError);
  EXPECT_EQ(m.patches()[0].name, "walls"); // a refused list changes nothing
  auto processor = merged;
  processor[2].type = "processor";
  EXPECT_THROW(m.set_patches(processor), RunError);
}

} // namespace
} // namespace vtank::mesh
