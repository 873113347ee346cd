#pragma once
/// General polyhedral test meshes (for geometry and order-of-accuracy tests).
#include "vtank/mesh/poly_mesh.hpp"

#include <array>

namespace vtank::mesh {

/// Box [lo, hi] of n coarse cells per direction in a checkerboard: "even" cells (i+j+k even) are
/// split into 2×2×2 hexahedra, "odd" cells stay whole and become 24-face, 26-point polyhedra
/// (each side split into four quads matching the refined neighbours), like the split-hex cells
/// of snappyHexMesh. Patches xmin, xmax, ymin, ymax, zmin, zmax (type "patch").
[[nodiscard]] PolyMesh checkerboard_polyhedral_box(const Vec3 &lo, const Vec3 &hi,
                                                   std::array<Index, 3> n);

/// One cell thick variant of checkerboard_polyhedral_box() for 2-D (empty-z) cases: "even" cells
/// (i+j even) are split into 2×2×1 hexahedra, "odd" cells stay whole and become 16-face,
/// 18-point polyhedra: each side two quads matching the split neighbours (a hanging node in the
/// middle of each side of the 2-D cell), top and bottom four quads each (a quadtree-like 2-D
/// checkerboard, extruded). Uniform refinement keeps the cell shapes (unlike the box variant with
/// n_z = 1, whose split cells are two layers thick at every level). Patches as the box variant.
[[nodiscard]] PolyMesh checkerboard_polyhedral_slab(const Vec3 &lo, const Vec3 &hi,
                                                    std::array<Index, 2> n);

/// Median-dual polyhedral mesh of a tetrahedral mesh: one cell per primal point, made of the
/// parts of the surrounding tetrahedra nearest to it (cut through edge midpoints, face centroids
/// and tet centroids). The face between two cells collects the pieces around their primal edge
/// into one (non-planar) polygon; boundary points get cells closed by boundary faces that keep
/// the primal patch. Throws InputError if a cell of `tets` is not a tetrahedron.
[[nodiscard]] PolyMesh median_dual(const PolyMesh &tets);

/// median_dual() of box_mesh(lo, hi, n, CellKind::tetrahedra).
[[nodiscard]] PolyMesh median_dual_box(const Vec3 &lo, const Vec3 &hi, std::array<Index, 3> n);

} // namespace vtank::mesh
