#pragma once
/// Built-in multi-block structured mesh generator with grading (after OpenFOAM's blockMesh):
/// boxes, 2-D channels and an O-grid around a circular cylinder, as hexahedra, prisms or
/// tetrahedra; plus random interior distortion for order-of-accuracy tests.
#include "vtank/mesh/poly_mesh.hpp"

#include <array>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace vtank::mesh {

/// Cells produced from each structured hexahedron.
enum class CellKind {
  hexahedra,
  prisms,    ///< 2 prisms per hex, split across the local (x, y) diagonal, extruded in z
  tetrahedra ///< 6 tetrahedra per hex (Kuhn/Freudenthal split; conforming between hexes)
};

/// One structured block: nodes at parametric (s, t, u) ∈ [0, 1]³ mapped either trilinearly
/// between `vertices` (blockMesh order: 0-3 bottom counter-clockwise, 4-7 top) or by `map`.
struct Block {
  std::array<Vec3, 8> vertices{};
  /// Optional parametric map (s, t, u) → x; replaces the trilinear map (must be right-handed).
  std::function<Vec3(double, double, double)> map;
  std::array<Index, 3> cells{1, 1, 1};
  /// blockMesh simpleGrading: last cell size / first cell size along s, t, u.
  std::array<double, 3> grading{1.0, 1.0, 1.0};
  /// Patch of each block face (s=0, s=1, t=0, t=1, u=0, u=1); "" = shared with a block.
  std::array<std::string, 6> patches{};
  std::string zone; ///< cell zone name ("" = none)
};

struct BlockMeshSpec {
  std::vector<Block> blocks;
  /// (name, type) of every patch named by the blocks; unnamed ones get type "patch".
  std::vector<std::pair<std::string, std::string>> patch_types;
  CellKind kind = CellKind::hexahedra;
};

/// Generates the mesh; block nodes that coincide (1e-9 of the extent) are merged.
[[nodiscard]] PolyMesh generate_block_mesh(const BlockMeshSpec &spec);

/// Node positions along one block edge for n cells with blockMesh grading `ratio`.
[[nodiscard]] std::vector<double> graded_positions(Index n, double ratio);

/// Box [lo, hi] with n cells per direction; patches xmin, xmax, ymin, ymax, zmin, zmax
/// (type "patch"; set `empty_z` for a 2-D case: zmin/zmax become one patch "frontAndBack" of
/// type "empty").
[[nodiscard]] PolyMesh box_mesh(const Vec3 &lo, const Vec3 &hi, std::array<Index, 3> n,
                                CellKind kind = CellKind::hexahedra,
                                std::array<double, 3> grading = {1.0, 1.0, 1.0},
                                bool empty_z = false);

/// 2-D plane channel [0, L] × [0, H], one cell of thickness `thickness`, walls graded towards
/// both walls (wall_grading = centre cell size / wall cell size); patches inlet, outlet,
/// bottomWall, topWall (wall), frontAndBack (empty).
[[nodiscard]] PolyMesh channel_2d(double length, double height, Index nx, Index ny,
                                  double wall_grading, double thickness = 0.1,
                                  CellKind kind = CellKind::hexahedra);

/// O-grid around a circular cylinder of radius r on the z axis out to radius r_outer: four
/// blocks of n_around/4 cells each (n_around divisible by 4), n_radial cells graded by
/// radial_grading (outer/inner size), nz cells over `span`. Patches: cylinder (wall), farfield
/// (patch), and either back/front (patch) or, if two_d, frontAndBack (empty).
[[nodiscard]] PolyMesh cylinder_o_grid(double r, double r_outer, Index n_around, Index n_radial,
                                       double radial_grading, double span, Index nz, bool two_d,
                                       CellKind kind = CellKind::hexahedra);

/// O-grid around a NACA 4-digit symmetric foil (thickness ratio `thickness`, e.g. 0.12 for NACA
/// 0012; closed trailing edge, last coefficient −0.1036) of chord `chord` along x with its leading
/// edge at the origin, out to a circle of radius `r_outer` about mid-chord. Surface nodes are
/// cosine-spaced (θ uniform, x = c(1 + cos θ)/2); the same block layout and patches as
/// cylinder_o_grid, with "foil" (wall) instead of "cylinder". Abbott & von Doenhoff (1959) §6.4.
[[nodiscard]] PolyMesh naca_o_grid(double thickness, double chord, double r_outer, Index n_around,
                                   Index n_radial, double radial_grading, double span, Index nz,
                                   bool two_d, CellKind kind = CellKind::hexahedra);

/// Upper-surface half thickness y_t(x) of a NACA 4-digit section with a closed trailing edge [m].
[[nodiscard]] double naca_half_thickness(double thickness, double chord, double x);

/// Moves every point that lies on no boundary face other than "empty" ones by a pseudo-random
/// displacement of up to `amplitude` × (shortest edge at that point) per component. On meshes
/// with empty patches (2-D) the motion is in the x-y plane and identical for points with the same
/// (x, y). Topology is unchanged; deterministic for a given seed.
[[nodiscard]] PolyMesh distort_mesh(const PolyMesh &mesh, double amplitude, unsigned seed);

/// Same topology, new point positions (patches and zones kept).
[[nodiscard]] PolyMesh with_points(const PolyMesh &mesh, std::vector<Vec3> points);

} // namespace vtank::mesh
