#include "vtank/fv/fv_mesh.hpp"

#include "vtank/core/error.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <string>

namespace vtank::fv {

FvMesh::FvMesh(const mesh::PolyMesh &m) : mesh_(&m) {
  const auto nf = static_cast<std::size_t>(m.n_faces());
  nbr_.assign(nf, -1);
  weight_.assign(nf, 1.0);
  delta_coeff_.assign(nf, 0.0);
  Index n_coupled = m.n_internal_faces();
  for (Index p = 0; p < static_cast<Index>(m.patches().size()); ++p)
    n_coupled += is_coupled_patch(p) ? m.patches()[uz(p)].size : 0;
  coupled_.reserve(uz(n_coupled));
  for (Index f = 0; f < m.n_internal_faces(); ++f) {
    coupled_.push_back(f);
    nbr_[uz(f)] = m.neighbour(f);
  }
  for (Index p = 0; p < static_cast<Index>(m.patches().size()); ++p) {
    if (!is_coupled_patch(p))
      continue;
    const auto &patch = m.patches()[uz(p)];
    for (Index f = patch.start; f < patch.end(); ++f) {
      coupled_.push_back(f);
      nbr_[uz(f)] = m.halo_cell(f);
    }
  }
  // Faces other than empty-patch ones, as contiguous ranges; the empty faces' area per cell.
  non_empty_ranges_.emplace_back(0, m.n_internal_faces());
  for (Index p = 0; p < static_cast<Index>(m.patches().size()); ++p) {
    const auto &patch = m.patches()[uz(p)];
    if (is_empty_patch(p)) {
      if (empty_area_sums_.empty())
        empty_area_sums_.assign(uz(m.n_cells()), Vec3::Zero());
      for (Index f = patch.start; f < patch.end(); ++f)
        empty_area_sums_[uz(m.owner(f))] += m.face_area(f);
    } else if (patch.size > 0) {
      if (non_empty_ranges_.back().second == patch.start)
        non_empty_ranges_.back().second = patch.end();
      else
        non_empty_ranges_.emplace_back(patch.start, patch.end());
    }
  }
  // Front and back of a one-layer slab cancel exactly on extruded meshes: nothing to add then.
  if (std::all_of(empty_area_sums_.begin(), empty_area_sums_.end(),
                  [](const Vec3 &a) { return a.isZero(0.0); }))
    std::vector<Vec3>().swap(empty_area_sums_);
  // Boundary-condition cells: owners of faces on patches that carry a condition.
  boundary_slot_.assign(uz(m.n_faces() - m.n_internal_faces()), -1);
  for (Index p = 0; p < static_cast<Index>(m.patches().size()); ++p) {
    if (is_coupled_patch(p) || is_empty_patch(p))
      continue;
    const auto &patch = m.patches()[uz(p)];
    for (Index f = patch.start; f < patch.end(); ++f)
      boundary_cells_.push_back(m.owner(f));
  }
  std::sort(boundary_cells_.begin(), boundary_cells_.end());
  boundary_cells_.erase(std::unique(boundary_cells_.begin(), boundary_cells_.end()),
                        boundary_cells_.end());
  boundary_cells_.shrink_to_fit();
  for (Index p = 0; p < static_cast<Index>(m.patches().size()); ++p) {
    if (is_coupled_patch(p) || is_empty_patch(p))
      continue;
    const auto &patch = m.patches()[uz(p)];
    for (Index f = patch.start; f < patch.end(); ++f) {
      const auto it = std::lower_bound(boundary_cells_.begin(), boundary_cells_.end(), m.owner(f));
      boundary_slot_[uz(f - m.n_internal_faces())] =
          static_cast<Index>(it - boundary_cells_.begin());
    }
  }
  for (Index f = 0; f < m.n_faces(); ++f) {
    const Vec3 &s = m.face_area(f);
    const Vec3 &xf = m.face_centre(f);
    const Vec3 &xp = m.cell_centre(m.owner(f));
    const Index n = nbr_[uz(f)];
    const Vec3 d = n >= 0 ? Vec3(m.cell_centre(n) - xp) : Vec3(xf - xp);
    const double ds = d.dot(s);
    if (!(ds > 0.0)) {
      throw InputError("face " + std::to_string(f) + " of cell " + std::to_string(m.owner(f)) +
                       ": cell-centre distance is not positive along the face normal "
                       "(inverted or degenerate cell)");
    }
    delta_coeff_[uz(f)] = std::sqrt(s.squaredNorm()) / ds;
    if (n >= 0) {
      const double own = std::abs(s.dot(xf - xp));
      const double nei = std::abs(s.dot(m.cell_centre(n) - xf));
      weight_[uz(f)] = nei / (own + nei);
    }
  }
  // Global matrix rows: contiguous per rank in rank order; halo rows from their owners.
  const auto &comm = m.halo().comm();
  const std::int64_t mine = m.n_cells();
  const auto counts = comm.allgatherv(std::span<const std::int64_t>(&mine, 1));
  std::int64_t start = 0;
  for (int r = 0; r < comm.rank(); ++r)
    start += counts[static_cast<std::size_t>(r)];
  std::vector<double> rows(uz(m.n_total_cells()), -1.0);
  for (Index c = 0; c < m.n_cells(); ++c)
    rows[uz(c)] = static_cast<double>(start + c);
  exchange(rows, 1);
  row_start_ = start;
  halo_row_.reserve(rows.size() - uz(m.n_cells()));
  for (std::size_t c = uz(m.n_cells()); c < rows.size(); ++c)
    halo_row_.push_back(static_cast<std::int64_t>(rows[c]));
}

bool FvMesh::is_coupled_patch(Index p) const { return mesh_->patches()[uz(p)].type == "processor"; }

bool FvMesh::is_empty_patch(Index p) const { return mesh_->patches()[uz(p)].type == "empty"; }

double FvMesh::global_sum(double v) const { return mesh_->halo().comm().sum(v); }

void FvMesh::exchange(std::span<double> data, int n_components) const {
  if (!mesh_->halo().empty())
    mesh_->halo().exchange(data, n_components);
}

const std::vector<Mat3> &FvMesh::least_squares_inverse() const {
  if (ls_inverse_.empty() && mesh_->n_cells() > 0) {
    // Same partners and summation order as the gradient's right side (gradient.cpp).
    std::vector<Mat3> gram(uz(mesh_->n_cells()), Mat3::Zero());
    auto add = [&](Index c, const Vec3 &x) {
      const Vec3 d = x - mesh_->cell_centre(c);
      const double w = 1.0 / d.squaredNorm();
      gram[uz(c)] += w * d * d.transpose();
    };
    for (Index f = 0; f < mesh_->n_faces(); ++f) {
      const Index n = nbr_[uz(f)], o = mesh_->owner(f);
      if (n >= 0) {
        add(o, mesh_->cell_centre(n));
        if (n < mesh_->n_cells())
          add(n, mesh_->cell_centre(o));
      } else {
        add(o, mesh_->face_centre(f));
      }
    }
    for (auto &g : gram)
      g = Mat3(g.inverse());
    ls_inverse_ = std::move(gram);
  }
  return ls_inverse_;
}

bool FvMesh::one_entry_per_face() const {
  if (one_entry_per_face_ < 0) {
    const auto &pat = *pattern();
    std::vector<bool> used(static_cast<std::size_t>(pat.nnz()), false);
    bool unique = true;
    for (Index i = 0; i < pat.n_faces() && unique; ++i) {
      for (const auto pos : {pat.upper_pos(i), pat.lower_pos(i)}) {
        if (pos < 0)
          continue;
        unique = unique && !used[static_cast<std::size_t>(pos)];
        used[static_cast<std::size_t>(pos)] = true;
      }
    }
    one_entry_per_face_ = unique ? 1 : 0;
  }
  return one_entry_per_face_ == 1;
}

const std::shared_ptr<const linalg::CsrPattern> &FvMesh::pattern() const {
  if (!pattern_) {
    std::vector<Index> o, n;
    o.reserve(coupled_.size());
    n.reserve(coupled_.size());
    for (Index f : coupled_) {
      o.push_back(mesh_->owner(f));
      n.push_back(nbr_[uz(f)]);
    }
    linalg::RowLayout layout;
    const auto &comm = mesh_->halo().comm();
    layout.comm = comm.is_serial() ? MPI_COMM_SELF : comm.mpi_comm();
    layout.row_start = mesh_->n_cells() > 0 ? row_start_ : 0;
    layout.n_global = comm.sum(static_cast<std::int64_t>(mesh_->n_cells()));
    layout.halo_global = halo_row_;
    pattern_ = std::make_shared<linalg::CsrPattern>(mesh_->n_cells(), o, n, std::move(layout));
  }
  return pattern_;
}

} // namespace vtank::fv
