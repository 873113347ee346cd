// METIS decomposition, local meshes and halo exchange; run on 1, 2 and 4 ranks (mpiexec).
#include "vtank/core/error.hpp"
#include "vtank/mesh/block_mesh.hpp"
#include "vtank/mesh/foam_mesh.hpp"
#include "vtank/mesh/partition.hpp"
#include "vtank/mesh/polyhedral_mesh.hpp"
#include "vtank/par/communicator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace vtank {
namespace {

using mesh::PolyMesh;

double owned_volume(const PolyMesh &m) {
  double v = 0;
  for (Index c = 0; c < m.n_cells(); ++c) {
    v += m.cell_volume(c);
  }
  return v;
}

// Decomposes `global` on this communicator and checks the invariants of the local meshes.
void check_decomposition(const PolyMesh &global, mesh::PartitionMethod method) {
  const auto comm = par::Communicator::world();
  const auto part = mesh::partition_cells(global, comm.size(), method);
  const PolyMesh local = mesh::extract_local_mesh(global, part, comm);
  EXPECT_EQ(mesh::distribute(global, comm, method).n_cells(), local.n_cells());
  // Every global cell is owned exactly once; volumes and patch areas add up.
  EXPECT_EQ(comm.sum(static_cast<std::int64_t>(local.n_cells())), global.n_cells());
  EXPECT_NEAR(comm.sum(owned_volume(local)), owned_volume(global), 1e-13 * owned_volume(global));
  ASSERT_GE(local.patches().size(), global.patches().size());
  for (std::size_t p = 0; p < global.patches().size(); ++p) {
    EXPECT_EQ(local.patches()[p].name, global.patches()[p].name);
    double a = 0.0;
    for (Index f = local.patches()[p].start; f < local.patches()[p].end(); ++f) {
      a += local.face_area_magnitude(f);
    }
    double ga = 0.0;
    for (Index f = global.patches()[p].start; f < global.patches()[p].end(); ++f) {
      ga += global.face_area_magnitude(f);
    }
    EXPECT_NEAR(comm.sum(a), ga, 1e-13 * std::max(ga, 1e-300));
  }
  // Owned cells and their faces keep the undecomposed geometry bit for bit.
  for (Index c = 0; c < local.n_cells(); ++c) {
    const auto g = static_cast<Index>(local.global_cell(c));
    EXPECT_EQ(local.cell_volume(c), global.cell_volume(g));
    EXPECT_EQ(local.cell_centre(c), global.cell_centre(g));
    EXPECT_EQ(local.cell_faces(c).size(), global.cell_faces(g).size());
  }
  // Each processor face has a halo cell whose centre is that of the global neighbour cell.
  std::int64_t processor_faces = 0;
  for (const auto &patch : local.patches()) {
    if (patch.type != "processor") {
      continue;
    }
    EXPECT_NE(patch.neighbour_rank, comm.rank());
    for (Index f = patch.start; f < patch.end(); ++f) {
      ++processor_faces;
      const Index h = local.halo_cell(f);
      ASSERT_GE(h, local.n_cells());
      ASSERT_LT(h, local.n_total_cells());
      EXPECT_EQ(local.halo_owner_rank(h), patch.neighbour_rank);
      // S_f points from the owned cell towards the halo cell.
      EXPECT_GT(local.face_area(f).dot(local.cell_centre(h) - local.cell_centre(local.owner(f))),
                0.0);
    }
  }
  // Internal faces cut by the decomposition appear once on each side.
  std::int64_t cut = 0;
  for (Index f = 0; f < global.n_internal_faces(); ++f) {
    cut += part[static_cast<std::size_t>(global.owner(f))] !=
                   part[static_cast<std::size_t>(global.neighbour(f))]
               ? 1
               : 0;
  }
  EXPECT_EQ(comm.sum(processor_faces), 2 * cut);
  if (comm.is_serial()) {
    EXPECT_EQ(processor_faces, 0);
  }
  // Halo exchange of a scalar (the global id) and of a vector (the cell centre).
  std::vector<double> id(static_cast<std::size_t>(local.n_total_cells()), -1.0);
  std::vector<Vec3> centre(static_cast<std::size_t>(local.n_total_cells()), Vec3::Zero());
  for (Index c = 0; c < local.n_cells(); ++c) {
    id[static_cast<std::size_t>(c)] = static_cast<double>(local.global_cell(c));
    centre[static_cast<std::size_t>(c)] = local.cell_centre(c);
  }
  local.halo().exchange(id);
  local.halo().exchange(std::span<double>(centre.data()->data(), 3 * centre.size()), 3);
  for (Index h = local.n_cells(); h < local.n_total_cells(); ++h) {
    EXPECT_EQ(id[static_cast<std::size_t>(h)], static_cast<double>(local.global_cell(h)));
    EXPECT_EQ(centre[static_cast<std::size_t>(h)], local.cell_centre(h));
  }
}

TEST(Decomposition, MetisHexBox) {
  check_decomposition(mesh::box_mesh(Vec3(0, 0, 0), Vec3(1, 1, 1), {8, 6, 5}),
                      mesh::PartitionMethod::metis);
}

TEST(Decomposition, SlabsDistortedTetBox) {
  check_decomposition(mesh::distort_mesh(mesh::box_mesh(Vec3(0, 0, 0), Vec3(2, 1, 1), {6, 3, 3},
                                                        mesh::CellKind::tetrahedra),
                                         0.2, 3),
                      mesh::PartitionMethod::slabs);
}

TEST(Decomposition, MetisPolyhedralDual) {
  check_decomposition(mesh::median_dual_box(Vec3(0, 0, 0), Vec3(1, 1, 1), {4, 4, 4}),
                      mesh::PartitionMethod::metis);
}

TEST(Decomposition, MetisPitzDaily) {
  check_decomposition(
      mesh::read_foam_mesh(std::string(VTANK_SOURCE_DIR) + "/data/meshes/pitzDaily"),
      mesh::PartitionMethod::metis);
}

TEST(Decomposition, TooManyRanksIsAnErrorOnEveryRank) {
  const auto comm = par::Communicator::world();
  if (comm.is_serial()) {
    const auto one = mesh::box_mesh(Vec3(0, 0, 0), Vec3(1, 1, 1), {1, 1, 1});
    EXPECT_THROW((void)mesh::partition_cells(one, 2), InputError);
    return;
  }
  const auto tiny = mesh::box_mesh(Vec3(0, 0, 0), Vec3(1, 1, 1), {1, 1, 1});
  EXPECT_THROW((void)mesh::distribute(tiny, comm), InputError);
}

} // namespace
} // namespace vtank
