// Mapped starts (flow/restart/field_mapping.hpp, mapped_start.hpp): a linear field maps exactly
// onto another (distorted) mesh; onto the same mesh the values come back bit-for-bit; points
// outside the source mesh take their nearest source cell's value and are counted; a checkpoint
// of a coarse cavity run maps onto a finer cavity through its manifest's [mesh] table.
#include "solver_fixtures.hpp"
#include "vtank/core/error.hpp"
#include "vtank/flow/case/cfd_case.hpp"
#include "vtank/flow/restart/field_mapping.hpp"
#include "vtank/flow/restart/mapped_start.hpp"
#include "vtank/flow/restart/solver_checkpoint.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>

using namespace vtank;
using namespace vtank::flow;

namespace {

std::vector<Vec3> centres(const mesh::PolyMesh &m) {
  std::vector<Vec3> x;
  for (Index c = 0; c < m.n_cells(); ++c)
    x.push_back(m.cell_centre(c));
  return x;
}

double linear(const Vec3 &x) { return 1.0 + 2.0 * x.x() - 3.0 * x.y() + 0.5 * x.z(); }

} // namespace

TEST(FieldMapping, LinearFieldMapsExactlyOntoAnotherMesh) {
  // Distorted 3-D source (so the gradients are genuinely least squares), box target.
  const auto source =
      mesh::distort_mesh(mesh::box_mesh(Vec3::Zero(), Vec3(1.0, 1.0, 0.5), {9, 7, 3},
                                        mesh::CellKind::hexahedra, {1.0, 1.0, 1.0}, false),
                         0.15, 3);
  const auto target = mesh::box_mesh(Vec3::Zero(), Vec3(1.0, 1.0, 0.5), {13, 11, 4},
                                     mesh::CellKind::tetrahedra, {1.0, 1.0, 1.0}, false);
  std::vector<double> phi;
  std::vector<Vec3> u;
  for (const auto &x : centres(source)) {
    phi.push_back(linear(x));
    u.emplace_back(linear(x), -linear(x), 2.0 * x.z());
  }
  const auto x = centres(target);
  const FieldMapper mapper(source, x);
  EXPECT_EQ(mapper.n_outside(), 0);
  const auto mapped = mapper.map(std::span<const double>(phi));
  const auto mapped_u = mapper.map(std::span<const Vec3>(u));
  double err = 0.0, err_u = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    err = std::max(err, std::abs(mapped[i] - linear(x[i])));
    err_u =
        std::max(err_u, (mapped_u[i] - Vec3(linear(x[i]), -linear(x[i]), 2.0 * x[i].z())).norm());
  }
  EXPECT_LT(err, 1e-12);
  EXPECT_LT(err_u, 1e-12);
}

TEST(FieldMapping, LinearFieldMapsExactlyOnTwoDimensionalSlabs) {
  // 2-D meshes: no spread across the thickness (the gradient's pseudo-inverse drops z).
  const auto source = mesh::distort_mesh(test::square(1.0, 10), 0.2, 5);
  const auto target = test::square(1.0, 23);
  std::vector<double> phi;
  for (const auto &x : centres(source))
    phi.push_back(linear(x));
  const auto x = centres(target);
  const FieldMapper mapper(source, x);
  const auto mapped = mapper.map(std::span<const double>(phi));
  double err = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i)
    err = std::max(err, std::abs(mapped[i] - linear(x[i])));
  EXPECT_LT(err, 1e-12);
  EXPECT_EQ(mapper.n_outside(), 0);
}

TEST(FieldMapping, SameMeshReproducesTheFieldsBitForBit) {
  const auto m = mesh::distort_mesh(test::square(1.0, 12), 0.2, 9);
  std::vector<double> phi;
  for (const auto &x : centres(m))
    phi.push_back(std::sin(7.0 * x.x()) * std::exp(x.y()));
  const FieldMapper mapper(m, centres(m));
  const auto mapped = mapper.map(std::span<const double>(phi));
  ASSERT_EQ(mapped.size(), phi.size());
  for (std::size_t i = 0; i < phi.size(); ++i)
    EXPECT_EQ(mapped[i], phi[i]) << i;
}

TEST(FieldMapping, PointsOutsideTakeTheNearestCellAndAreCounted) {
  const auto source = test::square(1.0, 8);
  std::vector<double> phi;
  for (const auto &x : centres(source))
    phi.push_back(linear(x));
  // A wider target [-0.25, 1.25]²: its centres outside [0, 1]² are outside the source.
  const auto target = mesh::box_mesh(Vec3(-0.25, -0.25, 0.0), Vec3(1.25, 1.25, 0.1), {12, 12, 1},
                                     mesh::CellKind::hexahedra, {1.0, 1.0, 1.0}, true);
  const auto x = centres(target);
  const FieldMapper mapper(source, x);
  const auto mapped = mapper.map(std::span<const double>(phi));
  std::int64_t outside = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const bool out = x[i].x() < 0.0 || x[i].x() > 1.0 || x[i].y() < 0.0 || x[i].y() > 1.0;
    if (out) {
      ++outside;
      // The nearest source centre: clamp to the outermost centres (1/16 ... 15/16).
      const Vec3 near(std::clamp(x[i].x(), 1.0 / 16.0, 15.0 / 16.0),
                      std::clamp(x[i].y(), 1.0 / 16.0, 15.0 / 16.0), x[i].z());
      EXPECT_NEAR(mapped[i], linear(near), 1e-12) << x[i].transpose();
    } else {
      EXPECT_NEAR(mapped[i], linear(x[i]), 1e-12);
    }
  }
  EXPECT_EQ(outside, 12 * 12 - 8 * 8);
  EXPECT_EQ(mapper.n_outside(), outside);
  EXPECT_GT(mapper.max_outside_distance(), 0.0);
}

TEST(FieldMapping, CheckpointOfACoarseRunStartsAFinerOne) {
  // A coarse cavity run (16², 20 SIMPLE iterations) mapped onto 24² through the manifest's
  // [mesh] table: u, p follow the source to interpolation accuracy, fluxes are rebuilt.
  MeshSettings coarse_settings;
  coarse_settings.generator = "cavity";
  coarse_settings.cells = {16.0, 16.0, 1.0};
  const auto coarse = build_case_mesh(coarse_settings);
  const fv::FvMesh coarse_fv(coarse);
  SolverSettings s;
  s.algorithm = Algorithm::simple;
  s.reference_point = Vec3(0.5, 0.5, 0.05);
  s.momentum_solver.solver = "symgs";
  s.pressure_solver.solver = "cg";
  s.pressure_solver.preconditioner = "amg";
  std::vector<FlowBoundary> b{{"fixedWalls", FlowBoundaryType::no_slip_wall},
                              {"lid", FlowBoundaryType::no_slip_wall}};
  b[1].translation = Vec3(1.0, 0.0, 0.0);
  IncompressibleSolver source(coarse_fv, 0.01, b, s);
  source.initialise_fluxes();
  for (int i = 0; i < 20; ++i)
    source.advance();
  const auto root =
      std::filesystem::temp_directory_path() / ("vtank_map_test_" + std::to_string(::getpid()));
  const auto dir = (root / "step").string();
  write_solver_checkpoint(dir, source, "[mesh]\ngenerator = \"cavity\"\ncells = [16, 16, 1]\n");
  MeshSettings fine_settings = coarse_settings;
  fine_settings.cells = {24.0, 24.0, 1.0};
  const auto fine = build_case_mesh(fine_settings);
  const fv::FvMesh fine_fv(fine);
  SolverSettings t = s;
  t.algorithm = Algorithm::pimple;
  IncompressibleSolver target(fine_fv, 0.01, b, t);
  const auto report = map_checkpoint(dir, target, true);
  EXPECT_EQ(report.source_cells, 256);
  EXPECT_EQ(report.target_cells, 576);
  EXPECT_EQ(report.outside, 0);
  EXPECT_EQ(target.time(), 0.0); // a steady source has no time
  // A developing cavity flow below the lid speed, and the rebuilt fluxes are those of the
  // mapped u (linear interpolation to the faces).
  double umax = 0.0;
  for (Index c = 0; c < fine.n_cells(); ++c)
    umax = std::max(umax, target.velocity()[c].norm());
  EXPECT_GT(umax, 0.1);
  EXPECT_LT(umax, 1.0);
  const Index f = fine.n_internal_faces() / 2;
  const double w = fine_fv.weight(f);
  const Vec3 uf =
      w * target.velocity()[fine.owner(f)] + (1.0 - w) * target.velocity()[fine.neighbour(f)];
  EXPECT_DOUBLE_EQ(target.flux()[static_cast<std::size_t>(f)], uf.dot(fine.face_area(f)));
  // A checkpoint without a [mesh] table cannot be mapped.
  write_solver_checkpoint(dir, source, "");
  IncompressibleSolver again(fine_fv, 0.01, b, t);
  EXPECT_THROW((void)map_checkpoint(dir, again, false), InputError);
  std::filesystem::remove_all(root);
}
