#include "vtank/core/error.hpp"
#include "vtank/mesh/partition.hpp"

#include <algorithm>
#include <map>

namespace vtank::mesh {
namespace {

std::size_t uz(Index i) { return static_cast<std::size_t>(i); }

} // namespace

PolyMesh extract_local_mesh(const PolyMesh &global, const std::vector<int> &cell_rank,
                            const par::Communicator &comm) {
  const int me = comm.rank();
  if (cell_rank.size() != uz(global.n_cells())) {
    throw RunError("extract_local_mesh: partition size does not match the mesh");
  }
  std::vector<Index> local_cell(uz(global.n_cells()), -1);
  std::vector<std::int64_t> owned_global;
  for (Index c = 0; c < global.n_cells(); ++c) {
    if (cell_rank[uz(c)] == me) {
      local_cell[uz(c)] = static_cast<Index>(owned_global.size());
      owned_global.push_back(c);
    }
  }
  // Faces: internal among owned cells; processor faces per neighbour rank; owned boundary.
  std::vector<Index> internal;
  std::map<int, std::vector<Index>> processor; // rank -> global faces (ascending)
  std::vector<std::vector<Index>> boundary(global.patches().size());
  for (Index f = 0; f < global.n_internal_faces(); ++f) {
    const bool o = cell_rank[uz(global.owner(f))] == me;
    const bool n = cell_rank[uz(global.neighbour(f))] == me;
    if (o && n) {
      internal.push_back(f);
    } else if (o || n) {
      processor[cell_rank[uz(o ? global.neighbour(f) : global.owner(f))]].push_back(f);
    }
  }
  for (std::size_t p = 0; p < global.patches().size(); ++p) {
    const auto &patch = global.patches()[p];
    for (Index f = patch.start; f < patch.end(); ++f) {
      if (cell_rank[uz(global.owner(f))] == me) {
        boundary[p].push_back(f);
      }
    }
  }
  // Halo cells ordered by (owner rank, global id).
  std::map<std::pair<int, Index>, Index> halo_index;
  for (const auto &[rank, faces] : processor) {
    for (Index f : faces) {
      const Index other =
          cell_rank[uz(global.owner(f))] == me ? global.neighbour(f) : global.owner(f);
      halo_index.emplace(std::pair{rank, other}, 0);
    }
  }
  const auto n_owned = static_cast<Index>(owned_global.size());
  std::vector<PolyMesh::HaloCell> halo_cells;
  std::map<Index, Index> halo_of_global;
  for (auto &[key, index] : halo_index) {
    index = n_owned + static_cast<Index>(halo_cells.size());
    halo_of_global[key.second] = index;
    halo_cells.push_back(
        {key.first, key.second, global.cell_centre(key.second), global.cell_volume(key.second)});
  }

  // Points used by local faces, compacted in global order.
  std::vector<Index> local_point(uz(global.n_points()), -1);
  auto mark = [&](Index f) {
    for (Index p : global.face_points(f)) {
      local_point[uz(p)] = 0;
    }
  };
  for (Index f : internal) {
    mark(f);
  }
  for (const auto &[rank, faces] : processor) {
    std::for_each(faces.begin(), faces.end(), mark);
  }
  for (const auto &faces : boundary) {
    std::for_each(faces.begin(), faces.end(), mark);
  }
  std::vector<Vec3> points;
  for (Index p = 0; p < global.n_points(); ++p) {
    if (local_point[uz(p)] == 0) {
      local_point[uz(p)] = static_cast<Index>(points.size());
      points.push_back(global.point(p));
    }
  }

  std::vector<Index> offsets{0};
  std::vector<Index> face_points;
  std::vector<Index> owner;
  std::vector<Index> neighbour;
  std::vector<Index> face_halo; // per boundary face
  std::vector<Index> local_face(uz(global.n_faces()), -1);
  std::vector<Vec3> face_centres;
  std::vector<Vec3> face_areas;
  std::vector<std::uint8_t> reversed_face;
  auto emit = [&](Index f, Index local_owner, bool reverse) {
    reversed_face.push_back(reverse ? 1 : 0);
    face_centres.push_back(global.face_centre(f));
    face_areas.push_back(reverse ? Vec3(-global.face_area(f)) : global.face_area(f));
    const auto pts = global.face_points(f);
    for (std::size_t k = 0; k < pts.size(); ++k) {
      face_points.push_back(local_point[uz(reverse ? pts[pts.size() - 1 - k] : pts[k])]);
    }
    offsets.push_back(static_cast<Index>(face_points.size()));
    local_face[uz(f)] = static_cast<Index>(owner.size());
    owner.push_back(local_owner);
  };
  for (Index f : internal) {
    emit(f, local_cell[uz(global.owner(f))], false);
    neighbour.push_back(local_cell[uz(global.neighbour(f))]);
  }
  std::vector<Patch> patches;
  for (std::size_t p = 0; p < global.patches().size(); ++p) {
    Patch patch = global.patches()[p];
    patch.start = static_cast<Index>(owner.size());
    for (Index f : boundary[p]) {
      emit(f, local_cell[uz(global.owner(f))], false);
      face_halo.push_back(-1);
    }
    patch.size = static_cast<Index>(owner.size()) - patch.start;
    patches.push_back(patch);
  }
  std::vector<par::HaloNeighbour> neighbours;
  for (const auto &[rank, faces] : processor) {
    Patch patch{"procBoundary" + std::to_string(me) + "to" + std::to_string(rank), "processor",
                static_cast<Index>(owner.size()), 0, rank};
    par::HaloNeighbour nb;
    nb.rank = rank;
    std::vector<std::pair<Index, Index>> send; // (global id, local owned cell)
    for (Index f : faces) {
      const bool mine_is_owner = cell_rank[uz(global.owner(f))] == me;
      const Index mine = mine_is_owner ? global.owner(f) : global.neighbour(f);
      const Index other = mine_is_owner ? global.neighbour(f) : global.owner(f);
      emit(f, local_cell[uz(mine)], !mine_is_owner);
      face_halo.push_back(halo_of_global[other]);
      send.emplace_back(mine, local_cell[uz(mine)]);
    }
    std::sort(send.begin(), send.end());
    send.erase(std::unique(send.begin(), send.end()), send.end());
    for (const auto &[g, l] : send) {
      nb.send_cells.push_back(l);
    }
    for (const auto &[key, index] : halo_index) {
      if (key.first == rank) {
        nb.recv_cells.push_back(index);
      }
    }
    patch.size = static_cast<Index>(owner.size()) - patch.start;
    patches.push_back(patch);
    neighbours.push_back(std::move(nb));
  }
  PolyMesh local(std::move(points), std::move(offsets), std::move(face_points), std::move(owner),
                 std::move(neighbour), std::move(patches), n_owned);
  std::vector<Vec3> cell_centres;
  std::vector<double> cell_volumes;
  for (std::int64_t g : owned_global) {
    cell_centres.push_back(global.cell_centre(static_cast<Index>(g)));
    cell_volumes.push_back(global.cell_volume(static_cast<Index>(g)));
  }
  local.adopt_geometry(std::move(face_centres), std::move(face_areas), std::move(cell_centres),
                       std::move(cell_volumes));
  std::vector<Zone> cell_zones;
  for (const auto &z : global.cell_zones()) {
    Zone lz{z.name, {}, {}};
    for (Index c : z.items) {
      if (local_cell[uz(c)] >= 0) {
        lz.items.push_back(local_cell[uz(c)]);
      }
    }
    cell_zones.push_back(std::move(lz));
  }
  local.set_cell_zones(std::move(cell_zones));
  std::vector<Zone> face_zones;
  for (const auto &z : global.face_zones()) {
    Zone lz{z.name, {}, {}};
    for (std::size_t i = 0; i < z.items.size(); ++i) {
      if (local_face[uz(z.items[i])] >= 0) {
        lz.items.push_back(local_face[uz(z.items[i])]);
        const std::uint8_t flip = i < z.flip.size() ? z.flip[i] : 0;
        lz.flip.push_back(flip ^ reversed_face[uz(local_face[uz(z.items[i])])]);
      }
    }
    face_zones.push_back(std::move(lz));
  }
  local.set_face_zones(std::move(face_zones));
  local.set_parallel(std::move(halo_cells), std::move(face_halo), std::move(owned_global),
                     par::HaloPattern(comm, std::move(neighbours)));
  return local;
}

} // namespace vtank::mesh
