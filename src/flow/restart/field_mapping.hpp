#pragma once
/// Mapping cell fields from one mesh onto the cell centres of another (a mapped start, as
/// OpenFOAM's mapFields; docs/flow.md "Starting from a coarser run").
///
/// At a target point x inside the source mesh: φ(x) = φ_S + ∇φ_S·(x − x_S) in the source cell S
/// containing x, ∇φ_S the weighted least-squares gradient (weights 1/d²) over the face
/// neighbours of S (pseudo-inverse: 2-D slabs have no z spread). Exact for linear fields, so
/// second-order accurate for smooth ones; at x = x_S it returns φ_S bit-for-bit. Points outside
/// the source mesh (a coarse polygonal cylinder cuts into a finer one's fluid) take the value of
/// the nearest source cell (first order) and are counted. S is found by a walk from the nearest
/// source cell centre (bucket grid) across the face x lies beyond, so the set-up costs
/// O(n log n)-ish, not O(n_target · n_source).
#include "vtank/mesh/poly_mesh.hpp"

#include <cstdint>
#include <span>
#include <utility>
#include <vector>

namespace vtank::flow {

class FieldMapper {
public:
  /// `source`: a whole (serial) mesh; `targets`: the points to map to [m].
  FieldMapper(const mesh::PolyMesh &source, std::span<const Vec3> targets);

  /// Values at the targets of a field given per source cell (size source.n_cells()).
  [[nodiscard]] std::vector<double> map(std::span<const double> source_values) const;
  [[nodiscard]] std::vector<Vec3> map(std::span<const Vec3> source_values) const;

  [[nodiscard]] std::size_t n_targets() const { return offsets_.size() - 1; }
  /// Targets outside the source mesh (given the nearest source cell's value).
  [[nodiscard]] std::int64_t n_outside() const { return n_outside_; }
  /// Largest distance of an outside target from its nearest source cell centre [m].
  [[nodiscard]] double max_outside_distance() const { return max_outside_distance_; }

private:
  /// φ(target i) = Σ_k weight_k φ[cell_k] for k in [offsets_[i], offsets_[i + 1]).
  std::vector<std::size_t> offsets_;
  std::vector<std::pair<Index, double>> stencil_;
  std::int64_t n_outside_ = 0;
  double max_outside_distance_ = 0.0;
};

} // namespace vtank::flow
