#pragma once
/// Mesh quality measures with OpenFOAM checkMesh definitions (so figures compare one-to-one),
/// and the hard errors that make a mesh unusable (each message names the entity).
/// Targets from ../shared/spec/flow-solver.md: non-orthogonality < 50°, aspect ratio ≲ 20,
/// face warp < 50°.
#include "vtank/mesh/poly_mesh.hpp"

#include <string>
#include <vector>

namespace vtank::mesh {

struct QualityReport {
  Index n_points = 0, n_faces = 0, n_internal_faces = 0, n_cells = 0;
  Index n_hexahedra = 0, n_prisms = 0, n_pyramids = 0, n_tetrahedra = 0, n_polyhedra = 0;
  double total_volume = 0, min_volume = 0, max_volume = 0;
  Index min_volume_cell = -1;
  /// Angle between the owner→neighbour centre vector and S_f over internal faces [deg].
  double max_non_orthogonality_deg = 0, average_non_orthogonality_deg = 0;
  Index max_non_orthogonality_face = -1;
  /// checkMesh skewness: distance of the face centre from the point where the line between
  /// the cell centres (boundary: the mirrored owner centre) crosses the face, over that line's
  /// length.
  double max_skewness = 0;
  Index max_skewness_face = -1;
  /// checkMesh aspect ratio: max/min of the per-direction sums of |S_f| components over the
  /// solution directions, and in 3-D at least (Σ|S_f| components)/(6 V^⅔).
  double max_aspect_ratio = 0;
  Index max_aspect_ratio_cell = -1;
  /// Largest angle between a face's sub-triangle normal and its area vector [deg].
  double max_face_warp_deg = 0;
  Index max_face_warp_face = -1;
  /// Largest |Σ ±S_f| / Σ|S_f| of a cell (0 for closed cells).
  double max_cell_openness = 0;
  Index n_empty_directions = 0;      ///< 1 for 2-D cases with empty patches
  std::vector<std::string> errors;   ///< unusable mesh: each names the entity
  std::vector<std::string> warnings; ///< beyond the spec's quality targets
  [[nodiscard]] bool ok() const { return errors.empty(); }
};

/// Measures `mesh` and lists its errors (zero/negative volumes, inverted face pyramids, open
/// cells, duplicate faces) — at most `max_messages` of each kind, then a count.
[[nodiscard]] QualityReport check_mesh_quality(const PolyMesh &mesh, std::size_t max_messages = 10);

/// Human-readable report (counts, quality table, errors and warnings).
[[nodiscard]] std::string format_quality_report(const QualityReport &report);

} // namespace vtank::mesh
