#pragma once
/// Meshes for the flow-solver benchmarks: the DFG "flow around a cylinder" channel of
/// Schäfer & Turek (1996) as a graded multi-block hexahedral mesh, and extrusion of a 2-D
/// (one cell thick) mesh into a 3-D mesh of several layers.
#include "vtank/mesh/poly_mesh.hpp"

#include <string>

namespace vtank::mesh {

/// Geometry of the DFG 2-D benchmarks (Schäfer & Turek 1996, "Benchmark computations of laminar
/// flow around a cylinder", Notes Numer. Fluid Mech. 52): channel [0, 2.2] × [0, 0.41] m,
/// cylinder of diameter 0.1 m centred at (0.2, 0.2) m.
struct DfgGeometry {
  static constexpr double length = 2.2;   ///< channel length [m]
  static constexpr double height = 0.41;  ///< channel height H [m]
  static constexpr double diameter = 0.1; ///< cylinder diameter D [m]
  static constexpr double centre_x = 0.2; ///< cylinder centre x [m]
  static constexpr double centre_y = 0.2; ///< cylinder centre y [m]
};

/// Cell counts of dfg_cylinder_2d relative to those of its level (n = 8 · 2^level); all 1 gives
/// the uniformly refined family (896 · 4^level cells). Counts are rounded to whole cells.
struct DfgRefinement {
  double around = 1.0; ///< around · n cells per quarter of the cylinder and per side of the square
  double radial = 1.0; ///< radial · n cells across the O-grid ring (cylinder to square)
  double wake = 1.0;   ///< wake · 4n cells along x downstream of the square (x ∈ [0.3, 2.2] m)
};

/// Cells of dfg_cylinder_2d(level): 896 · 4^level.
[[nodiscard]] Index dfg_cylinder_2d_cells(int level);

/// Cells of dfg_cylinder_2d(level, refinement): with n = 8 · 2^level and the rounded counts
/// a = around · n, r = radial · n, w = wake · 4n, b = n/2: 4ar + (b + w)(2b + a) + 2ab.
/// Throws InputError for arguments dfg_cylinder_2d rejects.
[[nodiscard]] Index dfg_cylinder_2d_cells(int level, const DfgRefinement &refinement);

/// DFG 2-D cylinder channel as hexahedra one cell thick over z ∈ [0, depth] m. Twelve blocks: an
/// O-grid ring of four blocks between the cylinder and the square [0.1, 0.3]² (graded towards the
/// cylinder, ratio 3 between the outer and inner radial cell), and eight Cartesian blocks around
/// it, graded so that their cells next to the square match the ring's outer cells and grow
/// towards the inlet, the walls and the outlet. With
/// n = 8 · 2^level: 4n cells around the cylinder, n radially, n along each side of the square,
/// n/2 across the inlet column and the top and bottom rows, 4n downstream (level 0 … 7).
/// Patches in this order: inlet (patch, x = 0), outlet (patch, x = 2.2), walls (wall, y = 0 and
/// y = 0.41), cylinder (wall), frontAndBack (empty). The cylinder is an inscribed polygon with
/// 4n sides. Throws InputError for a level outside [0, 7] or depth <= 0.
[[nodiscard]] PolyMesh dfg_cylinder_2d(int level, double depth = 0.1);

/// The same channel with the cell counts of `refinement` (docs/flow-verification.md, DFG 2D-2):
/// `around` refines the cylinder surface and, through the square's sides, the wake's core rows
/// (y ∈ [0.1, 0.3] m) where the shear layers leave the cylinder; `radial` the ring towards the
/// cylinder (stronger grading, the ring's outer cell kept for radial >= 1); `wake` the
/// streamwise spacing downstream (its first cell still matches the ring's outer cell, so the
/// geometric growth towards the outlet is slower). The inlet column and the rows next to the
/// walls keep n/2 cells. Throws InputError as above,
/// and for a factor outside (0, 16] or a rounded count below 2.
[[nodiscard]] PolyMesh dfg_cylinder_2d(int level, const DfgRefinement &refinement,
                                       double depth = 0.1);

/// Extrudes a 2-D mesh (one cell thick: every point on z = z_min or z = z_max, front and back
/// faces in "empty" patches) into `n_layers` uniform layers over [z_min, z_min + depth]. Cells are
/// numbered layer by layer (cell c of layer k becomes c + k · n_cells). Non-empty patches keep
/// their names and types; the empty patches are replaced by "back" (z = z_min) and "front"
/// (z = z_min + depth), both of type `end_type`. Cell zones are copied to every layer; face zones
/// are dropped. Throws InputError when the mesh is not such a 2-D mesh.
[[nodiscard]] PolyMesh extrude_2d(const PolyMesh &mesh2d, Index n_layers, double depth,
                                  const std::string &end_type = "wall");

} // namespace vtank::mesh
