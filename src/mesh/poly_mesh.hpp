#pragma once
/// Face-based polyhedral finite-volume mesh in OpenFOAM ordering (OpenFOAM User Guide §5.1.2,
/// "polyMesh description"). All lengths in metres, areas m², volumes m³, global Cartesian frame.
///
/// Ordering (checked by the constructor):
///  - faces [0, n_internal_faces()) are internal: owner(f) < neighbour(f), sorted by owner and,
///    for the same owner, by neighbour ("upper-triangular" order);
///  - faces [n_internal_faces(), n_faces()) are boundary faces, grouped contiguously by patch in
///    the order of patches(); owner(f) is the only cell of a boundary face;
///  - a face's points are ordered so that the right-hand normal points out of the owner cell.
///
/// Parallel runs (see distribute() in partition.hpp): each rank holds its own cells, numbered
/// [0, n_cells()) — n_cells() == n_owned_cells() — followed by one layer of halo (ghost) cells
/// [n_cells(), n_total_cells()) that are owned by other ranks. Faces between an owned cell and a
/// halo cell are boundary faces of a patch of type "processor" (Patch::neighbour_rank set), like
/// OpenFOAM's processor patches; halo_cell(f) names the halo cell across such a face. Halo cells
/// carry cell_centre()/cell_volume() (copied from their owner rank) but no faces of their own:
/// cell_faces(c) is only defined for owned cells. Cell fields are sized n_total_cells() and their
/// halo part is refreshed with halo().exchange(...). In serial runs there are no halo cells and no
/// processor patches.
#include "vtank/core/types.hpp"
#include "vtank/par/halo.hpp"

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace vtank::mesh {

/// A boundary patch: the faces [start, start + size). Types follow OpenFOAM's names: "wall",
/// "patch", "empty" (2-D front/back), "symmetry", "symmetryPlane", "cyclic", "wedge",
/// "processor" (faces shared with rank neighbour_rank).
struct Patch {
  std::string name;
  std::string type = "patch";
  Index start = 0;
  Index size = 0;
  int neighbour_rank = -1; ///< only for type "processor"
  [[nodiscard]] Index end() const { return start + size; }
};

/// A named set of cells or faces (OpenFOAM cellZones/faceZones; Gmsh physical volumes).
struct Zone {
  std::string name;
  std::vector<Index> items;       ///< cell or face indices (ascending not required)
  std::vector<std::uint8_t> flip; ///< face zones only: 1 where the zone normal is reversed
};

/// The polyhedral mesh with its geometry (computed once at construction).
class PolyMesh {
public:
  PolyMesh() = default;

  /// Builds a mesh from OpenFOAM-ordered arrays (see the file comment). `n_cells` < 0 means
  /// max(owner, neighbour) + 1. Throws vtank::InputError naming the first offending entity
  /// (face/cell index) when the arrays are inconsistent or the order is not OpenFOAM's.
  PolyMesh(std::vector<Vec3> points, std::vector<Index> face_point_offsets,
           std::vector<Index> face_points, std::vector<Index> owner, std::vector<Index> neighbour,
           std::vector<Patch> patches, Index n_cells = -1);

  // --- counts -------------------------------------------------------------------------------
  /// Number of points (also after release_points()).
  [[nodiscard]] Index n_points() const { return n_points_; }
  [[nodiscard]] Index n_faces() const { return static_cast<Index>(owner_.size()); }
  [[nodiscard]] Index n_internal_faces() const { return static_cast<Index>(neighbour_.size()); }
  [[nodiscard]] Index n_boundary_faces() const { return n_faces() - n_internal_faces(); }
  /// Cells this rank owns and solves for (== n_owned_cells()).
  [[nodiscard]] Index n_cells() const { return n_cells_; }
  [[nodiscard]] Index n_owned_cells() const { return n_cells_; }
  /// Halo (ghost) cells appended after the owned cells (0 in serial).
  [[nodiscard]] Index n_halo_cells() const { return static_cast<Index>(halo_cells_.size()); }
  /// Owned + halo cells: the size of a cell field.
  [[nodiscard]] Index n_total_cells() const { return n_cells_ + n_halo_cells(); }

  // --- topology -----------------------------------------------------------------------------
  /// The point coordinates and face-point lists: RunError after release_points().
  [[nodiscard]] const std::vector<Vec3> &points() const {
    require_points();
    return points_;
  }
  [[nodiscard]] const Vec3 &point(Index p) const {
    require_points();
    return points_[static_cast<std::size_t>(p)];
  }
  [[nodiscard]] std::span<const Index> face_points(Index f) const {
    require_points();
    const auto b = static_cast<std::size_t>(face_point_offsets_[static_cast<std::size_t>(f)]);
    const auto e = static_cast<std::size_t>(face_point_offsets_[static_cast<std::size_t>(f) + 1]);
    return {face_points_.data() + b, e - b};
  }
  /// CSR arrays of the face-point lists (size n_faces()+1 and total point references).
  [[nodiscard]] const std::vector<Index> &face_point_offsets() const {
    require_points();
    return face_point_offsets_;
  }
  [[nodiscard]] const std::vector<Index> &face_point_list() const {
    require_points();
    return face_points_;
  }
  /// Frees the point coordinates and the face-point lists (≈ 90 B per hexahedral cell): the
  /// geometry (face centres and areas, cell centres and volumes) and the topology (owner,
  /// neighbour, patches, cell faces) stay. For runs that need nothing point-based afterwards
  /// (no field output, mesh motion, distribution, quality checks or probes located by faces):
  /// set those up first. Later calls of points(), point(), face_points(), face_point_offsets()
  /// and face_point_list() throw vtank::RunError; the points cannot be rebuilt from the rest.
  void release_points();
  /// False after release_points().
  [[nodiscard]] bool has_points() const { return !points_released_; }
  [[nodiscard]] Index owner(Index f) const { return owner_[static_cast<std::size_t>(f)]; }
  /// Neighbour cell of an internal face (f < n_internal_faces()).
  [[nodiscard]] Index neighbour(Index f) const { return neighbour_[static_cast<std::size_t>(f)]; }
  [[nodiscard]] const std::vector<Index> &owners() const { return owner_; }
  [[nodiscard]] const std::vector<Index> &neighbours() const { return neighbour_; }
  [[nodiscard]] bool is_internal(Index f) const { return f < n_internal_faces(); }
  [[nodiscard]] const std::vector<Patch> &patches() const { return patches_; }
  /// Replaces the patch list (names, types, how the boundary faces are split among them) without
  /// rebuilding the topology or the geometry; the patches must cover the boundary faces in order
  /// as at construction (InputError naming the first that does not). Not for distributed
  /// meshes (RunError if either list has a processor patch).
  void set_patches(std::vector<Patch> patches);
  /// Index into patches() of boundary face f (n_internal_faces() <= f < n_faces()).
  [[nodiscard]] Index patch_of_face(Index f) const;
  /// Index of the patch called `name`, or -1.
  [[nodiscard]] Index find_patch(const std::string &name) const;
  /// Faces of owned cell c (internal and boundary, ascending face index). The lists are built
  /// on first use (the solvers loop over faces and never need them; 28 B per hex cell).
  [[nodiscard]] std::span<const Index> cell_faces(Index c) const {
    if (cell_face_offsets_.size() != static_cast<std::size_t>(n_cells_) + 1)
      build_cell_faces();
    const auto b = static_cast<std::size_t>(cell_face_offsets_[static_cast<std::size_t>(c)]);
    const auto e = static_cast<std::size_t>(cell_face_offsets_[static_cast<std::size_t>(c) + 1]);
    return {cell_faces_.data() + b, e - b};
  }
  [[nodiscard]] const std::vector<Zone> &cell_zones() const { return cell_zones_; }
  [[nodiscard]] const std::vector<Zone> &face_zones() const { return face_zones_; }
  void set_cell_zones(std::vector<Zone> zones) { cell_zones_ = std::move(zones); }
  void set_face_zones(std::vector<Zone> zones) { face_zones_ = std::move(zones); }

  // --- geometry (OpenFOAM primitiveMesh method) ---------------------------------------------
  /// Face centroid: area-weighted centre of the triangles (edge, centre estimate), the estimate
  /// being the mean of the face's points.
  [[nodiscard]] const Vec3 &face_centre(Index f) const { return face_centres_[uz(f)]; }
  /// Face area vector S_f = ½ Σ (p_{i+1} − p_i) × (x_est − p_i), pointing out of the owner [m²].
  [[nodiscard]] const Vec3 &face_area(Index f) const { return face_areas_[uz(f)]; }
  /// |S_f| [m²] (recomputed from face_area(): not stored).
  [[nodiscard]] double face_area_magnitude(Index f) const { return face_areas_[uz(f)].norm(); }
  /// Cell centroid from pyramids (face, centre estimate), the estimate being the mean of the
  /// cell's face centres; defined for owned and halo cells.
  [[nodiscard]] const Vec3 &cell_centre(Index c) const { return cell_centres_[uz(c)]; }
  /// Cell volume = Σ_f ⅓ S_f·(x_f − x_est) over the cell's pyramids [m³] (owned and halo cells).
  [[nodiscard]] double cell_volume(Index c) const { return cell_volumes_[uz(c)]; }
  [[nodiscard]] const std::vector<Vec3> &face_centres() const { return face_centres_; }
  [[nodiscard]] const std::vector<Vec3> &face_areas() const { return face_areas_; }
  [[nodiscard]] const std::vector<Vec3> &cell_centres() const { return cell_centres_; }
  [[nodiscard]] const std::vector<double> &cell_volumes() const { return cell_volumes_; }

  // --- parallel -----------------------------------------------------------------------------
  /// Halo cell across processor-patch face f (in [n_cells(), n_total_cells())), -1 otherwise.
  [[nodiscard]] Index halo_cell(Index f) const;
  /// Global (undecomposed) index of owned or halo cell c; identity in serial.
  [[nodiscard]] std::int64_t global_cell(Index c) const;
  /// Rank that owns halo cell c (c >= n_cells()).
  [[nodiscard]] int halo_owner_rank(Index c) const {
    return halo_cells_[uz(c - n_cells_)].owner_rank;
  }
  /// Communication pattern that fills halo cells of a cell field from their owners.
  [[nodiscard]] const par::HaloPattern &halo() const { return halo_; }

  /// One halo cell as set up by distribute(): owner rank, global id and its geometry.
  struct HaloCell {
    int owner_rank = -1;
    std::int64_t global_id = -1;
    Vec3 centre = Vec3::Zero();
    double volume = 0.0;
  };
  /// Attaches the parallel description (used by distribute()): halo cells, the halo cell of
  /// each processor-patch face (indexed f − n_internal_faces(), -1 for other faces), the global
  /// ids of the owned cells and the exchange pattern.
  void set_parallel(std::vector<HaloCell> halo_cells, std::vector<Index> boundary_face_halo_cell,
                    std::vector<std::int64_t> owned_global_ids, par::HaloPattern pattern);

  /// Replaces the computed geometry of faces and owned cells (used by extract_local_mesh(): a
  /// decomposed mesh copies the undecomposed mesh's geometry, so owned cells and processor faces
  /// are bit-identical to the serial run and a processor face's S_f is exactly the negative on
  /// the two sides). Sizes must be n_faces() and n_cells().
  void adopt_geometry(std::vector<Vec3> face_centres, std::vector<Vec3> face_areas,
                      std::vector<Vec3> cell_centres, std::vector<double> cell_volumes);

private:
  static std::size_t uz(Index i) { return static_cast<std::size_t>(i); }
  void check_topology() const;
  void check_patches(const std::vector<Patch> &patches) const;
  void build_cell_faces() const;
  void compute_geometry();
  void require_points() const {
    if (points_released_)
      throw_points_released();
  }
  [[noreturn]] static void throw_points_released();

  std::vector<Vec3> points_;
  Index n_points_ = 0;
  bool points_released_ = false;
  std::vector<Index> face_point_offsets_{0};
  std::vector<Index> face_points_;
  std::vector<Index> owner_;
  std::vector<Index> neighbour_;
  std::vector<Patch> patches_;
  Index n_cells_ = 0;
  mutable std::vector<Index> cell_face_offsets_; ///< empty until cell_faces() is first used
  mutable std::vector<Index> cell_faces_;
  std::vector<Zone> cell_zones_;
  std::vector<Zone> face_zones_;

  std::vector<Vec3> face_centres_;
  std::vector<Vec3> face_areas_;
  std::vector<Vec3> cell_centres_;
  std::vector<double> cell_volumes_;

  std::vector<HaloCell> halo_cells_;
  std::vector<Index> boundary_face_halo_;
  std::vector<std::int64_t> global_ids_;
  par::HaloPattern halo_;
};

} // namespace vtank::mesh
