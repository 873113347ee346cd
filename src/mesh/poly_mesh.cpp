#include "vtank/mesh/poly_mesh.hpp"

#include "vtank/core/error.hpp"

#include <cmath>
#include <string>

namespace vtank::mesh {
namespace {

std::string str(Index i) { return std::to_string(i); }

} // namespace

PolyMesh::PolyMesh(std::vector<Vec3> points, std::vector<Index> face_point_offsets,
                   std::vector<Index> face_points, std::vector<Index> owner,
                   std::vector<Index> neighbour, std::vector<Patch> patches, Index n_cells)
    : points_(std::move(points)), face_point_offsets_(std::move(face_point_offsets)),
      face_points_(std::move(face_points)), owner_(std::move(owner)),
      neighbour_(std::move(neighbour)), patches_(std::move(patches)) {
  if (n_cells < 0) {
    Index max_cell = -1;
    for (Index c : owner_) {
      max_cell = std::max(max_cell, c);
    }
    for (Index c : neighbour_) {
      max_cell = std::max(max_cell, c);
    }
    n_cells = max_cell + 1;
  }
  n_cells_ = n_cells;
  n_points_ = static_cast<Index>(points_.size());
  // Readers and generators grow these by push_back: give back the spare capacity (up to half
  // of the mesh's topology memory) before the geometry is added.
  points_.shrink_to_fit();
  face_point_offsets_.shrink_to_fit();
  face_points_.shrink_to_fit();
  owner_.shrink_to_fit();
  neighbour_.shrink_to_fit();
  check_topology();
  build_cell_faces(); // also checks that every cell has at least 4 faces
  compute_geometry();
  // Released (not just cleared: `= {}` keeps the capacity); rebuilt by cell_faces() on first use.
  std::vector<Index>().swap(cell_face_offsets_);
  std::vector<Index>().swap(cell_faces_);
}

void PolyMesh::release_points() {
  std::vector<Vec3>().swap(points_);
  std::vector<Index>().swap(face_point_offsets_);
  std::vector<Index>().swap(face_points_);
  points_released_ = true;
}

void PolyMesh::throw_points_released() {
  throw RunError("mesh: the point coordinates and face-point lists were released after the "
                 "geometry was built (PolyMesh::release_points); whatever needs them (field "
                 "output, mesh motion, probes located by faces) must be set up before");
}

void PolyMesh::check_topology() const {
  const Index nf = n_faces();
  if (face_point_offsets_.size() != owner_.size() + 1) {
    throw InputError("mesh: " + std::to_string(owner_.size()) + " owners for " +
                     std::to_string(face_point_offsets_.size() - 1) + " faces");
  }
  if (neighbour_.size() > owner_.size()) {
    throw InputError("mesh: more neighbours (" + std::to_string(neighbour_.size()) +
                     ") than faces (" + str(nf) + ")");
  }
  if (face_point_offsets_.front() != 0 ||
      face_point_offsets_.back() != static_cast<Index>(face_points_.size())) {
    throw InputError("mesh: face point offsets do not span the face point list");
  }
  for (Index f = 0; f < nf; ++f) {
    const Index b = face_point_offsets_[uz(f)];
    const Index e = face_point_offsets_[uz(f) + 1];
    if (e - b < 3) {
      throw InputError("mesh: face " + str(f) + " has " + str(e - b) + " points (at least 3)");
    }
    for (Index k = b; k < e; ++k) {
      const Index p = face_points_[uz(k)];
      if (p < 0 || p >= n_points()) {
        throw InputError("mesh: face " + str(f) + " refers to point " + str(p) + " (mesh has " +
                         str(n_points()) + " points)");
      }
    }
    const Index o = owner_[uz(f)];
    if (o < 0 || o >= n_cells_) {
      throw InputError("mesh: face " + str(f) + " has owner cell " + str(o) + " (mesh has " +
                       str(n_cells_) + " cells)");
    }
  }
  for (Index f = 0; f < n_internal_faces(); ++f) {
    const Index o = owner_[uz(f)];
    const Index n = neighbour_[uz(f)];
    if (n < 0 || n >= n_cells_) {
      throw InputError("mesh: face " + str(f) + " has neighbour cell " + str(n) + " (mesh has " +
                       str(n_cells_) + " cells)");
    }
    if (n <= o) {
      throw InputError("mesh: internal face " + str(f) + " has owner " + str(o) + " >= neighbour " +
                       str(n) + " (OpenFOAM order needs owner < neighbour)");
    }
    if (f > 0) {
      const Index po = owner_[uz(f) - 1];
      const Index pn = neighbour_[uz(f) - 1];
      if (o < po || (o == po && n < pn)) {
        throw InputError("mesh: internal face " + str(f) + " (cells " + str(o) + "-" + str(n) +
                         ") is not in upper-triangular order after face " + str(f - 1) +
                         " (cells " + str(po) + "-" + str(pn) + ")");
      }
    }
  }
  check_patches(patches_);
}

void PolyMesh::check_patches(const std::vector<Patch> &patches) const {
  Index expected = n_internal_faces();
  for (const auto &p : patches) {
    if (p.start != expected || p.size < 0) {
      throw InputError("mesh: patch '" + p.name + "' starts at face " + str(p.start) + " with " +
                       str(p.size) + " faces; expected start " + str(expected));
    }
    expected = p.end();
  }
  if (expected != n_faces()) {
    throw InputError("mesh: patches cover faces up to " + str(expected) + " but the mesh has " +
                     str(n_faces()) + " faces (every boundary face must belong to a patch)");
  }
}

void PolyMesh::set_patches(std::vector<Patch> patches) {
  // The halo bookkeeping of a distributed mesh hangs on its processor patches.
  for (const auto *list : {&patches_, &patches})
    for (const auto &p : *list)
      if (p.type == "processor")
        throw RunError("PolyMesh::set_patches: not for a mesh with processor patches ('" + p.name +
                       "')");
  check_patches(patches);
  patches_ = std::move(patches);
}

void PolyMesh::build_cell_faces() const {
  std::vector<Index> count(uz(n_cells_) + 1, 0);
  for (Index f = 0; f < n_faces(); ++f) {
    ++count[uz(owner_[uz(f)]) + 1];
  }
  for (Index f = 0; f < n_internal_faces(); ++f) {
    ++count[uz(neighbour_[uz(f)]) + 1];
  }
  for (std::size_t c = 1; c < count.size(); ++c) {
    count[c] += count[c - 1];
  }
  cell_face_offsets_ = count;
  cell_faces_.assign(uz(count.back()), 0);
  std::vector<Index> fill(count.begin(), count.end() - 1);
  // Faces are visited in ascending order, so each cell's list comes out sorted.
  for (Index f = 0; f < n_faces(); ++f) {
    const Index o = owner_[uz(f)];
    cell_faces_[uz(fill[uz(o)]++)] = f;
    if (f < n_internal_faces()) {
      const Index n = neighbour_[uz(f)];
      cell_faces_[uz(fill[uz(n)]++)] = f;
    }
  }
  for (Index c = 0; c < n_cells_; ++c) {
    if (cell_face_offsets_[uz(c) + 1] - cell_face_offsets_[uz(c)] < 4) {
      throw InputError("mesh: cell " + str(c) + " has " +
                       str(cell_face_offsets_[uz(c) + 1] - cell_face_offsets_[uz(c)]) +
                       " faces (a closed cell needs at least 4)");
    }
  }
}

void PolyMesh::compute_geometry() {
  const auto nf = uz(n_faces());
  face_centres_.assign(nf, Vec3::Zero());
  face_areas_.assign(nf, Vec3::Zero());
  for (Index f = 0; f < n_faces(); ++f) {
    const auto pts = face_points(f);
    Vec3 estimate = Vec3::Zero();
    for (Index p : pts) {
      estimate += point(p);
    }
    estimate /= static_cast<double>(pts.size());
    Vec3 sum_n = Vec3::Zero();
    Vec3 sum_ac = Vec3::Zero();
    double sum_a = 0.0;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const Vec3 &a = point(pts[i]);
      const Vec3 &b = point(pts[(i + 1) % pts.size()]);
      const Vec3 n = (b - a).cross(estimate - a);
      const double mag = n.norm();
      sum_n += n;
      sum_a += mag;
      sum_ac += mag * (a + b + estimate);
    }
    face_centres_[uz(f)] = sum_a > 1e-300 ? Vec3(sum_ac / (3.0 * sum_a)) : estimate;
    face_areas_[uz(f)] = 0.5 * sum_n;
  }

  const auto nc = uz(n_cells_);
  cell_centres_.assign(nc, Vec3::Zero());
  cell_volumes_.assign(nc, 0.0);
  for (Index c = 0; c < n_cells_; ++c) {
    const auto faces = cell_faces(c);
    Vec3 estimate = Vec3::Zero();
    for (Index f : faces) {
      estimate += face_centres_[uz(f)];
    }
    estimate /= static_cast<double>(faces.size());
    double sum_v3 = 0.0; // 3 × volume
    Vec3 sum_vc = Vec3::Zero();
    for (Index f : faces) {
      const double sign = owner_[uz(f)] == c ? 1.0 : -1.0;
      const double v3 = sign * face_areas_[uz(f)].dot(face_centres_[uz(f)] - estimate);
      sum_v3 += v3;
      sum_vc += v3 * (0.75 * face_centres_[uz(f)] + 0.25 * estimate);
    }
    cell_volumes_[uz(c)] = sum_v3 / 3.0;
    cell_centres_[uz(c)] = std::abs(sum_v3) > 1e-300 ? Vec3(sum_vc / sum_v3) : estimate;
  }
}

Index PolyMesh::patch_of_face(Index f) const {
  for (std::size_t i = 0; i < patches_.size(); ++i) {
    if (f >= patches_[i].start && f < patches_[i].end()) {
      return static_cast<Index>(i);
    }
  }
  return -1;
}

Index PolyMesh::find_patch(const std::string &name) const {
  for (std::size_t i = 0; i < patches_.size(); ++i) {
    if (patches_[i].name == name) {
      return static_cast<Index>(i);
    }
  }
  return -1;
}

Index PolyMesh::halo_cell(Index f) const {
  if (f < n_internal_faces() || boundary_face_halo_.empty()) {
    return -1;
  }
  return boundary_face_halo_[uz(f - n_internal_faces())];
}

std::int64_t PolyMesh::global_cell(Index c) const {
  if (c >= n_cells_) {
    return halo_cells_[uz(c - n_cells_)].global_id;
  }
  return global_ids_.empty() ? c : global_ids_[uz(c)];
}

void PolyMesh::adopt_geometry(std::vector<Vec3> face_centres, std::vector<Vec3> face_areas,
                              std::vector<Vec3> cell_centres, std::vector<double> cell_volumes) {
  if (face_centres.size() != uz(n_faces()) || face_areas.size() != uz(n_faces()) ||
      cell_centres.size() != uz(n_cells_) || cell_volumes.size() != uz(n_cells_)) {
    throw RunError("PolyMesh::adopt_geometry: array sizes do not match the mesh");
  }
  face_centres_ = std::move(face_centres);
  face_areas_ = std::move(face_areas);
  cell_centres_ = std::move(cell_centres);
  cell_volumes_ = std::move(cell_volumes);
}

void PolyMesh::set_parallel(std::vector<HaloCell> halo_cells,
                            std::vector<Index> boundary_face_halo_cell,
                            std::vector<std::int64_t> owned_global_ids, par::HaloPattern pattern) {
  if (boundary_face_halo_cell.size() != uz(n_boundary_faces()) ||
      owned_global_ids.size() != uz(n_cells_)) {
    throw RunError("PolyMesh::set_parallel: array sizes do not match the mesh");
  }
  halo_cells_ = std::move(halo_cells);
  boundary_face_halo_ = std::move(boundary_face_halo_cell);
  global_ids_ = std::move(owned_global_ids);
  halo_ = std::move(pattern);
  cell_centres_.resize(uz(n_cells_));
  cell_volumes_.resize(uz(n_cells_));
  cell_centres_.reserve(uz(n_total_cells())); // exact size (push_back would double the capacity)
  cell_volumes_.reserve(uz(n_total_cells()));
  for (const auto &h : halo_cells_) {
    cell_centres_.push_back(h.centre);
    cell_volumes_.push_back(h.volume);
  }
}

} // namespace vtank::mesh
