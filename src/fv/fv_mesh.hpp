#pragma once
/// Finite-volume view of a PolyMesh: interpolation weights, delta coefficients and
/// non-orthogonal correction vectors (Jasak 1996, over-relaxed decomposition), the coupled
/// (internal + processor) faces and the global matrix numbering.
#include "vtank/linalg/csr_pattern.hpp"
#include "vtank/mesh/poly_mesh.hpp"

#include <memory>
#include <span>
#include <utility>
#include <vector>

namespace vtank::fv {

/// Geometry derived once per mesh (or mesh motion) for the FV operators. For every face f:
///  - the cell across it, nbr(f): neighbour, halo cell (processor faces) or -1 (boundary);
///  - d_f = x_N − x_P (x_f − x_P on boundary faces), delta_coeff(f) = 1/(n·d) [1/m];
///  - the over-relaxed split S_f = d_f |S_f|²/(d_f·S_f) + k_f, k_f = correction vector [m²];
///  - weight(f): linear-interpolation weight of the owner, |S·(x_N − x_f)|/(|S·(x_f − x_P)| +
///    |S·(x_N − x_f)|) (1 on boundary faces).
/// Stored per face: nbr, weight, delta_coeff (16 B + 4 B); d_f and k_f are recomputed from the
/// PolyMesh geometry on each call (same expressions as at construction, so bit-identical).
class FvMesh {
public:
  explicit FvMesh(const mesh::PolyMesh &mesh);

  [[nodiscard]] const mesh::PolyMesh &mesh() const { return *mesh_; }
  [[nodiscard]] Index n_cells() const { return mesh_->n_cells(); }
  [[nodiscard]] Index n_total_cells() const { return mesh_->n_total_cells(); }
  /// Internal faces followed by processor-patch faces: the faces between two cells.
  [[nodiscard]] std::span<const Index> coupled_faces() const { return coupled_; }
  [[nodiscard]] Index nbr(Index f) const { return nbr_[uz(f)]; }
  [[nodiscard]] double weight(Index f) const { return weight_[uz(f)]; }
  [[nodiscard]] double delta_coeff(Index f) const { return delta_coeff_[uz(f)]; }
  /// d_f = x_N − x_P (x_f − x_P on boundary faces) [m].
  [[nodiscard]] Vec3 delta(Index f) const {
    const Index n = nbr_[uz(f)];
    const Vec3 &xp = mesh_->cell_centre(mesh_->owner(f));
    return n >= 0 ? Vec3(mesh_->cell_centre(n) - xp) : Vec3(mesh_->face_centre(f) - xp);
  }
  /// k_f = S_f − d_f |S_f|²/(d_f·S_f), the over-relaxed non-orthogonal correction vector [m²].
  [[nodiscard]] Vec3 correction(Index f) const {
    const Vec3 &s = mesh_->face_area(f);
    const Vec3 d = delta(f);
    return s - d * (s.squaredNorm() / d.dot(s));
  }
  /// Skewness vector x_f − x_f' of a coupled face: x_f' = w x_P + (1 − w) x_N is where the line
  /// PN crosses the face plane, the point at which linear interpolation is exact [m].
  [[nodiscard]] Vec3 skew(Index f) const {
    const double w = weight(f);
    return mesh_->face_centre(f) -
           (w * mesh_->cell_centre(mesh_->owner(f)) + (1.0 - w) * mesh_->cell_centre(nbr(f)));
  }
  [[nodiscard]] Vec3 normal(Index f) const {
    return mesh_->face_area(f) / mesh_->face_area_magnitude(f);
  }
  /// True for patches whose faces are coupled to halo cells (type "processor").
  [[nodiscard]] bool is_coupled_patch(Index p) const;
  /// True for "empty" patches (2-D front/back): no flux, no condition.
  [[nodiscard]] bool is_empty_patch(Index p) const;

  /// Face ranges [first, second) that cover the internal faces and the faces of every patch
  /// that is not "empty", in face order (the whole mesh in one range when nothing is empty).
  [[nodiscard]] std::span<const std::pair<Index, Index>> non_empty_face_ranges() const {
    return non_empty_ranges_;
  }
  /// Σ S_f over the empty-patch faces of each owned cell [m²] (zero for the single layer of a
  /// 2-D slab, whose front and back cancel; not for a slab split across its thickness); empty
  /// when the mesh has no empty patch or every sum is exactly zero. A Gauss sum adds φ_P times
  /// this instead of visiting faces whose value is the owner's.
  [[nodiscard]] const std::vector<Vec3> &empty_area_sums() const { return empty_area_sums_; }

  /// Owned cells with a face on a non-coupled, non-empty patch, ascending: the rows of
  /// FvMatrix::boundary_diag (the boundary-condition diagonal is zero elsewhere).
  [[nodiscard]] std::span<const Index> boundary_cells() const { return boundary_cells_; }
  /// Index into boundary_cells() of the owner of boundary face f (f ≥ n_internal_faces());
  /// -1 on coupled and empty patches.
  [[nodiscard]] Index boundary_slot(Index f) const {
    return boundary_slot_[uz(f - mesh_->n_internal_faces())];
  }
  /// True when every coupled face has its own pair of entries in pattern() (no two faces join
  /// the same two cells), so that a CsrMatrix can hold an FvMatrix's off-diagonals.
  [[nodiscard]] bool one_entry_per_face() const;

  /// Matrix pattern over owned cells with coupled faces in coupled_faces() order.
  [[nodiscard]] const std::shared_ptr<const linalg::CsrPattern> &pattern() const;
  /// Global matrix row of local cell c (contiguous per rank, rank order).
  [[nodiscard]] std::int64_t matrix_row(Index c) const {
    return c < mesh_->n_cells() ? row_start_ + c : halo_row_[uz(c - mesh_->n_cells())];
  }
  /// Inverse Gram matrix of the least-squares gradient of every owned cell,
  /// (Σ_partners |d|⁻² d dᵀ)⁻¹ with d from the cell centre to each face partner (neighbour or
  /// halo cell centre, boundary face centre) [1/m⁰: |d|⁻² d dᵀ is dimensionless]. Geometry only:
  /// computed on first use and kept (72 B per cell).
  [[nodiscard]] const std::vector<Mat3> &least_squares_inverse() const;
  /// Sum over all ranks.
  [[nodiscard]] double global_sum(double v) const;
  /// Fills halo cells of a field of n_components doubles per cell (no-op in serial).
  void exchange(std::span<double> data, int n_components) const;

private:
  static std::size_t uz(Index i) { return static_cast<std::size_t>(i); }
  const mesh::PolyMesh *mesh_;
  std::vector<Index> coupled_, nbr_;
  std::vector<Index> boundary_cells_, boundary_slot_;
  std::vector<std::pair<Index, Index>> non_empty_ranges_;
  std::vector<Vec3> empty_area_sums_;
  mutable int one_entry_per_face_ = -1; ///< -1: not yet checked
  std::vector<double> weight_, delta_coeff_;
  std::int64_t row_start_ = 0;         ///< global matrix row of local cell 0
  std::vector<std::int64_t> halo_row_; ///< global matrix row of each halo cell
  mutable std::shared_ptr<const linalg::CsrPattern> pattern_;
  mutable std::vector<Mat3> ls_inverse_;
};

} // namespace vtank::fv
