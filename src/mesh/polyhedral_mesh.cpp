#include "vtank/mesh/polyhedral_mesh.hpp"

#include "vtank/core/error.hpp"
#include "vtank/mesh/block_mesh.hpp"
#include "vtank/mesh/mesh_builder.hpp"

#include <algorithm>
#include <map>

namespace vtank::mesh {
namespace {

std::size_t uz(Index i) { return static_cast<std::size_t>(i); }

// Outward faces of a hex in blockMesh node order (same table as MeshBuilder's).
constexpr int kHexFaces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                 {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
// Which side of the hex (axis, high?) each of those faces lies on.
constexpr int kHexFaceAxis[6] = {2, 2, 1, 0, 1, 0};
constexpr int kHexFaceHigh[6] = {0, 1, 0, 1, 1, 0};

} // namespace

namespace {

/// Checkerboard of n coarse cells; split[axis] = whether refined cells are halved along axis.
PolyMesh checkerboard(const Vec3 &lo, const Vec3 &hi, std::array<Index, 3> n,
                      std::array<Index, 3> split) {
  MeshBuilder builder;
  const std::array<Index, 3> m{split[0] * n[0] + 1, split[1] * n[1] + 1, split[2] * n[2] + 1};
  for (Index k = 0; k < m[2]; ++k) {
    for (Index j = 0; j < m[1]; ++j) {
      for (Index i = 0; i < m[0]; ++i) {
        const Vec3 s(static_cast<double>(i) / static_cast<double>(m[0] - 1),
                     static_cast<double>(j) / static_cast<double>(m[1] - 1),
                     static_cast<double>(k) / static_cast<double>(m[2] - 1));
        builder.add_point(lo + s.cwiseProduct(hi - lo));
      }
    }
  }
  auto id = [&](Index i, Index j, Index k) { return (k * m[1] + j) * m[0] + i; };
  auto fine_hex = [&](Index i, Index j, Index k) {
    return std::array<Index, 8>{
        id(i, j, k),     id(i + 1, j, k),     id(i + 1, j + 1, k),     id(i, j + 1, k),
        id(i, j, k + 1), id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1), id(i, j + 1, k + 1)};
  };
  const char *names[6] = {"xmin", "xmax", "ymin", "ymax", "zmin", "zmax"};
  for (const char *name : names) {
    builder.add_patch(name, "patch");
  }
  builder.set_boundary_classifier([&](std::span<const Index> face) -> Index {
    for (int axis = 0; axis < 3; ++axis) {
      for (int high = 0; high < 2; ++high) {
        const Index fixed = high != 0 ? m[uz(axis)] - 1 : 0;
        const bool on = std::all_of(face.begin(), face.end(), [&](Index p) {
          const Index ijk[3] = {p % m[0], (p / m[0]) % m[1], p / (m[0] * m[1])};
          return ijk[axis] == fixed;
        });
        if (on) {
          return 2 * axis + high;
        }
      }
    }
    return -1;
  });
  for (Index k = 0; k < n[2]; ++k) {
    for (Index j = 0; j < n[1]; ++j) {
      for (Index i = 0; i < n[0]; ++i) {
        const bool refined = (i + j + k) % 2 == 0;
        std::vector<std::vector<Index>> faces;
        for (Index c = 0; c < split[2]; ++c) {
          for (Index b = 0; b < split[1]; ++b) {
            for (Index a = 0; a < split[0]; ++a) {
              const auto hex = fine_hex(split[0] * i + a, split[1] * j + b, split[2] * k + c);
              if (refined) {
                builder.add_cell(CellShape::hexahedron, hex);
                continue;
              }
              // Outer faces of the sub-hex: low side of sub-index 0, high side of the last one.
              const Index sub[3] = {a, b, c};
              for (int f = 0; f < 6; ++f) {
                const int axis = kHexFaceAxis[f];
                const Index at = kHexFaceHigh[f] != 0 ? split[uz(axis)] - 1 : 0;
                if (sub[axis] == at) {
                  faces.push_back({hex[uz(kHexFaces[f][0])], hex[uz(kHexFaces[f][1])],
                                   hex[uz(kHexFaces[f][2])], hex[uz(kHexFaces[f][3])]});
                }
              }
            }
          }
        }
        if (!refined) {
          builder.add_polyhedron(faces);
        }
      }
    }
  }
  return builder.build();
}

} // namespace

PolyMesh checkerboard_polyhedral_box(const Vec3 &lo, const Vec3 &hi, std::array<Index, 3> n) {
  return checkerboard(lo, hi, n, {2, 2, 2});
}

PolyMesh checkerboard_polyhedral_slab(const Vec3 &lo, const Vec3 &hi, std::array<Index, 2> n) {
  return checkerboard(lo, hi, {n[0], n[1], 1}, {2, 2, 1});
}

PolyMesh median_dual(const PolyMesh &tets) {
  // Points: primal points keep their index; then edge midpoints, face centroids, tet centroids.
  std::vector<Vec3> pts = tets.points();
  std::map<std::pair<Index, Index>, Index> edge_point;
  auto edge_mid = [&](Index a, Index b) {
    const auto key = std::minmax(a, b);
    const auto it = edge_point.find(key);
    if (it != edge_point.end()) {
      return it->second;
    }
    pts.push_back(0.5 * (tets.point(a) + tets.point(b)));
    const auto id = static_cast<Index>(pts.size() - 1);
    edge_point.emplace(key, id);
    return id;
  };
  std::vector<Index> face_point(uz(tets.n_faces()));
  for (Index f = 0; f < tets.n_faces(); ++f) {
    if (tets.face_points(f).size() != 3) {
      throw InputError("median_dual: face " + std::to_string(f) + " is not a triangle");
    }
    pts.push_back(tets.face_centre(f));
    face_point[uz(f)] = static_cast<Index>(pts.size() - 1);
  }
  std::vector<Index> cell_point(uz(tets.n_cells()));
  std::map<std::pair<Index, Index>, std::vector<Index>> edge_tets;
  for (Index c = 0; c < tets.n_cells(); ++c) {
    const auto faces = tets.cell_faces(c);
    std::vector<Index> nodes;
    for (Index f : faces) {
      for (Index p : tets.face_points(f)) {
        if (std::find(nodes.begin(), nodes.end(), p) == nodes.end()) {
          nodes.push_back(p);
        }
      }
    }
    if (faces.size() != 4 || nodes.size() != 4) {
      throw InputError("median_dual: cell " + std::to_string(c) + " is not a tetrahedron");
    }
    Vec3 centroid = Vec3::Zero();
    for (Index p : nodes) {
      centroid += 0.25 * tets.point(p);
    }
    pts.push_back(centroid);
    cell_point[uz(c)] = static_cast<Index>(pts.size() - 1);
    for (std::size_t i = 0; i < 4; ++i) {
      for (std::size_t j = i + 1; j < 4; ++j) {
        edge_tets[std::minmax(nodes[i], nodes[j])].push_back(c);
      }
    }
  }
  auto area_of = [&](const std::vector<Index> &poly) {
    Vec3 a = Vec3::Zero();
    for (std::size_t i = 0; i < poly.size(); ++i) {
      a += pts[uz(poly[i])].cross(pts[uz(poly[(i + 1) % poly.size()])]);
    }
    return Vec3(0.5 * a);
  };
  auto face_has = [&](Index f, Index a, Index b) {
    const auto fp = tets.face_points(f);
    return std::find(fp.begin(), fp.end(), a) != fp.end() &&
           std::find(fp.begin(), fp.end(), b) != fp.end();
  };
  std::vector<std::vector<std::vector<Index>>> faces_of(uz(tets.n_points()));
  for (const auto &[edge, around] : edge_tets) {
    const auto [a, b] = edge;
    // The two faces of each tet around the edge, then walk tet → face → tet.
    std::map<Index, std::vector<Index>> face_tets;
    std::map<Index, std::array<Index, 2>> tet_faces;
    for (Index t : around) {
      std::array<Index, 2> two{-1, -1};
      int k = 0;
      for (Index f : tets.cell_faces(t)) {
        if (face_has(f, a, b) && k < 2) {
          two[uz(k++)] = f;
          face_tets[f].push_back(t);
        }
      }
      tet_faces[t] = two;
    }
    Index start_face = tet_faces[around.front()][0];
    bool on_boundary = false;
    for (const auto &[f, ts] : face_tets) {
      if (ts.size() == 1) {
        start_face = f;
        on_boundary = true;
        break;
      }
    }
    std::vector<Index> poly;
    if (on_boundary) {
      poly.push_back(edge_mid(a, b));
    }
    Index f = start_face;
    Index t = face_tets[f].front();
    for (std::size_t step = 0; step < around.size(); ++step) {
      poly.push_back(face_point[uz(f)]);
      poly.push_back(cell_point[uz(t)]);
      const auto &tf = tet_faces[t];
      f = tf[0] == f ? tf[1] : tf[0];
      const auto &next = face_tets[f];
      if (next.size() == 1) {
        break;
      }
      t = next[0] == t ? next[1] : next[0];
    }
    if (on_boundary) {
      poly.push_back(face_point[uz(f)]);
    }
    if (area_of(poly).dot(tets.point(b) - tets.point(a)) < 0) {
      std::reverse(poly.begin(), poly.end());
    }
    faces_of[uz(a)].push_back(poly);
    std::reverse(poly.begin(), poly.end());
    faces_of[uz(b)].push_back(std::move(poly));
  }
  MeshBuilder builder;
  for (const auto &patch : tets.patches()) {
    builder.add_patch(patch.name, patch.type);
  }
  for (std::size_t pi = 0; pi < tets.patches().size(); ++pi) {
    const auto &patch = tets.patches()[pi];
    for (Index f = patch.start; f < patch.end(); ++f) {
      const auto tri = tets.face_points(f);
      for (std::size_t i = 0; i < 3; ++i) {
        const Index a = tri[i];
        std::vector<Index> quad{a, edge_mid(a, tri[(i + 1) % 3]), face_point[uz(f)],
                                edge_mid(a, tri[(i + 2) % 3])};
        if (area_of(quad).dot(tets.face_area(f)) < 0) {
          std::reverse(quad.begin(), quad.end());
        }
        builder.tag_boundary_face(quad, static_cast<Index>(pi));
        faces_of[uz(a)].push_back(std::move(quad));
      }
    }
  }
  builder.set_points(std::move(pts));
  for (const auto &faces : faces_of) {
    builder.add_polyhedron(faces);
  }
  return builder.build();
}

PolyMesh median_dual_box(const Vec3 &lo, const Vec3 &hi, std::array<Index, 3> n) {
  return median_dual(box_mesh(lo, hi, n, CellKind::tetrahedra));
}

} // namespace vtank::mesh
