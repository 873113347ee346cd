#include "vtank/core/error.hpp"
#include "vtank/mesh/cell_shape.hpp"
#include "vtank/mesh/gmsh_mesh.hpp"

#include <algorithm>
#include <fstream>
#include <iomanip>
#include <map>
#include <set>

namespace vtank::mesh {
namespace {

int gmsh_type(CellShape shape) {
  switch (shape) {
  case CellShape::tetrahedron:
    return 4;
  case CellShape::hexahedron:
    return 5;
  case CellShape::prism:
    return 6;
  case CellShape::pyramid:
    return 7;
  }
  return 0;
}

} // namespace

void write_gmsh(const PolyMesh &mesh, const std::string &path) {
  std::vector<std::pair<int, std::vector<Index>>> cells;
  for (Index c = 0; c < mesh.n_cells(); ++c) {
    CellShape shape{};
    std::vector<Index> nodes;
    const bool standard = standard_cell(mesh, c, shape, nodes);
    cells.emplace_back(standard ? gmsh_type(shape) : 0, std::move(nodes));
    if (cells.back().first == 0) {
      throw InputError(SourceLocation{path, 0, ""},
                       "cell " + std::to_string(c) +
                           " is a polyhedron; MSH has no polyhedral elements (write OpenFOAM "
                           "or VTK instead)");
    }
  }
  // Volume entity of each cell: its first cell zone + 1, or 1 for cells in no zone.
  std::vector<int> volume(static_cast<std::size_t>(mesh.n_cells()), 0);
  for (std::size_t z = 0; z < mesh.cell_zones().size(); ++z) {
    for (Index c : mesh.cell_zones()[z].items) {
      if (volume[static_cast<std::size_t>(c)] == 0) {
        volume[static_cast<std::size_t>(c)] = static_cast<int>(z) + 1;
      }
    }
  }
  const int n_volumes = static_cast<int>(mesh.cell_zones().size()) + 1;
  std::ofstream out(path);
  if (!out) {
    throw RunError("cannot write " + path);
  }
  out << std::setprecision(17);
  out << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$PhysicalNames\n"
      << mesh.patches().size() + mesh.cell_zones().size() << "\n";
  for (std::size_t p = 0; p < mesh.patches().size(); ++p) {
    out << "2 " << p + 1 << " \"" << mesh.patches()[p].name << "\"\n";
  }
  for (std::size_t z = 0; z < mesh.cell_zones().size(); ++z) {
    out << "3 " << mesh.patches().size() + 2 + z << " \"" << mesh.cell_zones()[z].name << "\"\n";
  }
  out << "$EndPhysicalNames\n$Entities\n0 0 " << mesh.patches().size() << " " << n_volumes << "\n";
  for (std::size_t p = 0; p < mesh.patches().size(); ++p) {
    out << p + 1 << " 0 0 0 0 0 0 1 " << p + 1 << " 0\n";
  }
  out << "1 0 0 0 0 0 0 0 0\n"; // cells in no zone: no physical group
  for (int v = 1; v < n_volumes; ++v) {
    out << v + 1 << " 0 0 0 0 0 0 1 " << mesh.patches().size() + 1 + static_cast<std::size_t>(v)
        << " 0\n";
  }
  out << "$EndEntities\n$Nodes\n1 " << mesh.n_points() << " 1 " << mesh.n_points() << "\n3 1 0 "
      << mesh.n_points() << "\n";
  for (Index p = 1; p <= mesh.n_points(); ++p) {
    out << p << "\n";
  }
  for (const auto &x : mesh.points()) {
    out << x.x() << " " << x.y() << " " << x.z() << "\n";
  }
  // Element blocks: one per (patch, face type) and per (volume, element type).
  struct BlockKey {
    int dim, entity, type;
    auto operator<=>(const BlockKey &) const = default;
  };
  std::map<BlockKey, std::vector<std::vector<Index>>> blocks;
  for (std::size_t p = 0; p < mesh.patches().size(); ++p) {
    const auto &patch = mesh.patches()[p];
    for (Index f = patch.start; f < patch.end(); ++f) {
      const auto pts = mesh.face_points(f);
      const int type = pts.size() == 3 ? 2 : pts.size() == 4 ? 3 : 0;
      if (type == 0) {
        throw InputError(SourceLocation{path, 0, ""}, "boundary face " + std::to_string(f) +
                                                          " has " + std::to_string(pts.size()) +
                                                          " points; MSH needs triangles/quads");
      }
      blocks[{2, static_cast<int>(p) + 1, type}].emplace_back(pts.begin(), pts.end());
    }
  }
  for (Index c = 0; c < mesh.n_cells(); ++c) {
    auto &[type, nodes] = cells[static_cast<std::size_t>(c)];
    blocks[{3, volume[static_cast<std::size_t>(c)] + 1, type}].push_back(nodes);
  }
  std::size_t total = 0;
  for (const auto &[key, list] : blocks) {
    total += list.size();
  }
  out << "$EndNodes\n$Elements\n" << blocks.size() << " " << total << " 1 " << total << "\n";
  std::size_t tag = 1;
  for (const auto &[key, list] : blocks) {
    out << key.dim << " " << key.entity << " " << key.type << " " << list.size() << "\n";
    for (const auto &nodes : list) {
      out << tag++;
      for (Index n : nodes) {
        out << " " << n + 1;
      }
      out << "\n";
    }
  }
  out << "$EndElements\n";
}

} // namespace vtank::mesh
