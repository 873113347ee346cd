#include "vtank/mesh/cell_shape.hpp"

#include <algorithm>
#include <map>
#include <set>

namespace vtank::mesh {

bool standard_cell(const PolyMesh &m, Index c, CellShape &shape, std::vector<Index> &nodes) {
  const auto faces = m.cell_faces(c);
  auto outward = [&](Index f) {
    const auto p = m.face_points(f);
    std::vector<Index> v(p.begin(), p.end());
    if (m.owner(f) != c) {
      std::reverse(v.begin(), v.end());
    }
    return v;
  };
  std::vector<std::vector<Index>> tris;
  std::vector<std::vector<Index>> quads;
  std::set<Index> all;
  for (Index f : faces) {
    auto v = outward(f);
    all.insert(v.begin(), v.end());
    (v.size() == 3 ? tris : v.size() == 4 ? quads : tris).push_back(v);
    if (v.size() > 4) {
      return false;
    }
  }
  // Neighbours of a point along the cell's edges.
  std::map<Index, std::set<Index>> edges;
  for (Index f : faces) {
    const auto p = m.face_points(f);
    for (std::size_t i = 0; i < p.size(); ++i) {
      edges[p[i]].insert(p[(i + 1) % p.size()]);
      edges[p[(i + 1) % p.size()]].insert(p[i]);
    }
  }
  auto across = [&](Index p, const std::vector<Index> &base) {
    for (Index q : edges[p]) {
      if (std::find(base.begin(), base.end(), q) == base.end()) {
        return q;
      }
    }
    return Index{-1};
  };
  // A base face seen from outside is (0, k-1, ..., 1) in Gmsh order: reverse it.
  auto bottom = [](std::vector<Index> f) {
    std::reverse(f.begin() + 1, f.end());
    return f;
  };
  if (tris.size() == 4 && quads.empty() && all.size() == 4) {
    auto b = bottom(tris[0]);
    for (Index p : all) {
      if (std::find(b.begin(), b.end(), p) == b.end()) {
        b.push_back(p);
      }
    }
    shape = CellShape::tetrahedron;
    nodes = std::move(b);
    return true;
  }
  if (quads.size() == 6 && tris.empty() && all.size() == 8) {
    auto b = bottom(quads[0]);
    for (int i = 0; i < 4; ++i) {
      b.push_back(across(b[static_cast<std::size_t>(i)], b));
    }
    shape = CellShape::hexahedron;
    nodes = std::move(b);
    return true;
  }
  if (tris.size() == 2 && quads.size() == 3 && all.size() == 6) {
    auto b = bottom(tris[0]);
    for (int i = 0; i < 3; ++i) {
      b.push_back(across(b[static_cast<std::size_t>(i)], b));
    }
    shape = CellShape::prism;
    nodes = std::move(b);
    return true;
  }
  if (tris.size() == 4 && quads.size() == 1 && all.size() == 5) {
    auto b = bottom(quads[0]);
    for (Index p : all) {
      if (std::find(b.begin(), b.end(), p) == b.end()) {
        b.push_back(p);
      }
    }
    shape = CellShape::pyramid;
    nodes = std::move(b);
    return true;
  }
  return false;
}

} // namespace vtank::mesh
