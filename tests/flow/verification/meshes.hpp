#pragma once
// 2-D verification meshes (one cell thick in z, front/back "empty") of several cell kinds over a
// rectangle, refined by a uniform factor so that the nominal spacing h = (x1 − x0)/nx halves.
#include "vtank/mesh/block_mesh.hpp"
#include "vtank/mesh/polyhedral_mesh.hpp"

#include <cmath>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

namespace vtank::flow::verification {

enum class MeshKind {
  cartesian,  ///< uniform hexahedra
  distorted,  ///< hexahedra with random interior point motion (±0.15 of the local edge)
  triangles,  ///< prisms: each quad split along its diagonal
  polyhedral, ///< checkerboard of split-hex quads and 12-/24-face polyhedra
  wavy,       ///< hexahedra under a smooth sinusoidal map (skewed, non-orthogonal, smooth)
  /// one cell thick checkerboard: 2×2×1 split quads and whole 16-face cells with a hanging node
  /// mid-side (the polyhedral kind splits in z too, so its cells change shape with the level)
  polyhedral_slab
};

inline const char *to_string(MeshKind k) {
  switch (k) {
  case MeshKind::cartesian:
    return "cartesian";
  case MeshKind::distorted:
    return "distorted";
  case MeshKind::triangles:
    return "triangles";
  case MeshKind::polyhedral:
    return "polyhedral";
  case MeshKind::wavy:
    return "wavy";
  case MeshKind::polyhedral_slab:
    return "polyhedral_slab";
  }
  return "?";
}

/// The same mesh with the z patches ("zmin", "zmax") turned into "empty" ones (2-D).
inline mesh::PolyMesh with_empty_z(const mesh::PolyMesh &m) {
  std::vector<mesh::Patch> patches = m.patches();
  for (auto &p : patches)
    if (p.name == "zmin" || p.name == "zmax")
      p.type = "empty";
  return {m.points(),     m.face_point_offsets(), m.face_point_list(), m.owners(),
          m.neighbours(), std::move(patches),     m.n_cells()};
}

/// Rectangle [lo.x, hi.x] × [lo.y, hi.y] × [0, thickness] with nx × ny (nominal) cells; patches
/// xmin, xmax, ymin, ymax plus empty front/back.
inline mesh::PolyMesh rectangle_mesh(MeshKind kind, const Vec3 &lo, const Vec3 &hi, Index nx,
                                     Index ny, double thickness = 0.1) {
  const Vec3 a(lo.x(), lo.y(), 0.0), b(hi.x(), hi.y(), thickness);
  const std::array<double, 3> uniform{1.0, 1.0, 1.0};
  switch (kind) {
  case MeshKind::cartesian:
    return mesh::box_mesh(a, b, {nx, ny, 1}, mesh::CellKind::hexahedra, uniform, true);
  case MeshKind::distorted:
    return mesh::distort_mesh(
        mesh::box_mesh(a, b, {nx, ny, 1}, mesh::CellKind::hexahedra, uniform, true), 0.15, 4242u);
  case MeshKind::triangles:
    return mesh::box_mesh(a, b, {nx, ny, 1}, mesh::CellKind::prisms, uniform, true);
  case MeshKind::polyhedral:
    return with_empty_z(mesh::checkerboard_polyhedral_box(a, b, {nx, ny, 1}));
  case MeshKind::polyhedral_slab:
    return with_empty_z(mesh::checkerboard_polyhedral_slab(a, b, {nx, ny}));
  case MeshKind::wavy: {
    // x' = x + 0.06 L sin 2πξ sin 2πη (both components, L the side length): fixes the sides,
    // shears cells by up to 0.38 rad, the same map on every level (smooth refinement).
    const auto box = mesh::box_mesh(a, b, {nx, ny, 1}, mesh::CellKind::hexahedra, uniform, true);
    std::vector<Vec3> points = box.points();
    const double two_pi = 2.0 * std::numbers::pi;
    for (Vec3 &x : points) {
      const double xi = (x.x() - a.x()) / (b.x() - a.x()), eta = (x.y() - a.y()) / (b.y() - a.y());
      const double s = 0.06 * std::sin(two_pi * xi) * std::sin(two_pi * eta);
      x.x() += s * (b.x() - a.x());
      x.y() += s * (b.y() - a.y());
    }
    return mesh::with_points(box, std::move(points));
  }
  }
  return {};
}

/// Names of the four in-plane patches.
inline const std::vector<std::string> &side_patches() {
  static const std::vector<std::string> names{"xmin", "xmax", "ymin", "ymax"};
  return names;
}

} // namespace vtank::flow::verification
