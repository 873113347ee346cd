// Cell fields mapped onto another mesh's points (field_mapping.hpp).
#include "vtank/flow/restart/field_mapping.hpp"

#include "vtank/core/error.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace vtank::flow {
namespace {

std::size_t uz(Index i) { return static_cast<std::size_t>(i); }

/// Uniform buckets of the source cell centres for nearest-centre queries.
class CentreGrid {
public:
  explicit CentreGrid(const mesh::PolyMesh &m) : m_(m) {
    lo_ = hi_ = m.n_cells() > 0 ? m.cell_centre(0) : Vec3::Zero();
    for (Index c = 0; c < m.n_cells(); ++c) {
      lo_ = lo_.cwiseMin(m.cell_centre(c));
      hi_ = hi_.cwiseMax(m.cell_centre(c));
    }
    const Vec3 extent = hi_ - lo_;
    const double big = extent.maxCoeff();
    int dims = 0;
    double measure = 1.0;
    for (int k = 0; k < 3; ++k) {
      if (extent[k] > 1e-9 * big) {
        ++dims;
        measure *= extent[k];
      }
    }
    const double h =
        dims == 0 ? 1.0 : std::pow(measure / static_cast<double>(m.n_cells()), 1.0 / dims);
    for (int k = 0; k < 3; ++k) {
      const bool flat = !(extent[k] > 1e-9 * big);
      n_[uz(k)] = flat ? 1 : std::max<Index>(1, static_cast<Index>(std::ceil(extent[k] / h)));
      size_[k] = flat ? 1.0 : extent[k] / static_cast<double>(n_[uz(k)]);
    }
    min_size_ = std::numeric_limits<double>::max();
    for (int k = 0; k < 3; ++k)
      if (n_[uz(k)] > 1 || extent[k] > 1e-9 * big)
        min_size_ = std::min(min_size_, size_[k]);
    if (min_size_ == std::numeric_limits<double>::max())
      min_size_ = 1.0;
    start_.assign(uz(n_[0] * n_[1] * n_[2]) + 1, 0);
    for (Index c = 0; c < m.n_cells(); ++c)
      ++start_[bucket(index_of(m.cell_centre(c))) + 1];
    for (std::size_t b = 1; b < start_.size(); ++b)
      start_[b] += start_[b - 1];
    cells_.resize(uz(m.n_cells()));
    std::vector<std::size_t> fill(start_.begin(), start_.end() - 1);
    for (Index c = 0; c < m.n_cells(); ++c)
      cells_[fill[bucket(index_of(m.cell_centre(c)))]++] = c;
  }

  /// The cell whose centre is nearest to x (lowest index among ties) and its squared distance.
  [[nodiscard]] std::pair<Index, double> nearest(const Vec3 &x) const {
    const auto b0 = index_of(x);
    Index best = -1;
    double best_d2 = std::numeric_limits<double>::max();
    const Index r_max = std::max({n_[0], n_[1], n_[2]});
    const auto lo = [&](int a, Index r) { return std::max<Index>(0, b0[uz(a)] - r); };
    const auto hi = [&](int a, Index r) { return std::min<Index>(n_[uz(a)] - 1, b0[uz(a)] + r); };
    for (Index r = 0; r <= r_max; ++r) {
      for (Index i = lo(0, r); i <= hi(0, r); ++i) {
        for (Index j = lo(1, r); j <= hi(1, r); ++j) {
          for (Index k = lo(2, r); k <= hi(2, r); ++k) {
            if (std::max({std::abs(i - b0[0]), std::abs(j - b0[1]), std::abs(k - b0[2])}) != r)
              continue; // inside the ring: visited already
            const auto b = bucket({i, j, k});
            for (std::size_t q = start_[b]; q < start_[b + 1]; ++q) {
              const Index c = cells_[q];
              const double d2 = (m_.cell_centre(c) - x).squaredNorm();
              if (d2 < best_d2 || (d2 == best_d2 && c < best)) {
                best_d2 = d2;
                best = c;
              }
            }
          }
        }
      }
      // Centres in rings beyond r are at least r bucket sizes from the clamped point, and
      // no nearer to x than to its projection onto the box.
      const double bound = static_cast<double>(r) * min_size_;
      if (best >= 0 && best_d2 <= bound * bound)
        break;
    }
    return {best, best_d2};
  }

private:
  [[nodiscard]] std::array<Index, 3> index_of(const Vec3 &x) const {
    std::array<Index, 3> b{};
    for (int k = 0; k < 3; ++k) {
      const double s = (x[k] - lo_[k]) / size_[k];
      b[uz(k)] = std::clamp<Index>(static_cast<Index>(std::floor(std::isfinite(s) ? s : 0.0)), 0,
                                   n_[uz(k)] - 1);
    }
    return b;
  }
  [[nodiscard]] std::size_t bucket(const std::array<Index, 3> &b) const {
    return uz((b[2] * n_[1] + b[1]) * n_[0] + b[0]);
  }

  const mesh::PolyMesh &m_;
  Vec3 lo_, hi_, size_;
  double min_size_ = 1.0;
  std::array<Index, 3> n_{};
  std::vector<std::size_t> start_;
  std::vector<Index> cells_;
};

/// Signed distance of x beyond face f of cell c (positive: outside c through f).
double beyond(const mesh::PolyMesh &m, Index c, Index f, const Vec3 &x) {
  const Vec3 n = m.face_area(f) / m.face_area_magnitude(f);
  return (m.owner(f) == c ? 1.0 : -1.0) * n.dot(x - m.face_centre(f));
}

/// The cell containing x by a walk from `start`, or -1 when the walk leaves the mesh.
Index locate(const mesh::PolyMesh &m, Index start, const Vec3 &x) {
  Index c = start;
  for (int step = 0; step < 1000; ++step) {
    const double tolerance = 1e-9 * std::cbrt(m.cell_volume(c));
    Index exit = -1;
    double worst = tolerance;
    for (const Index f : m.cell_faces(c)) {
      const double d = beyond(m, c, f, x);
      if (d > worst) {
        worst = d;
        exit = f;
      }
    }
    if (exit < 0)
      return c;
    if (exit >= m.n_internal_faces())
      return -1; // beyond a boundary face
    c = m.owner(exit) == c ? m.neighbour(exit) : m.owner(exit);
  }
  return -1;
}

} // namespace

FieldMapper::FieldMapper(const mesh::PolyMesh &source, std::span<const Vec3> targets) {
  const auto &m = source;
  if (m.n_cells() == 0)
    throw InputError("mapping: the source mesh has no cells");
  const CentreGrid grid(m);
  offsets_.reserve(targets.size() + 1);
  offsets_.push_back(0);
  for (const Vec3 &x : targets) {
    const auto [nearest, d2] = grid.nearest(x);
    const Index s = locate(m, nearest, x);
    if (s < 0) {
      ++n_outside_;
      max_outside_distance_ = std::max(max_outside_distance_, std::sqrt(d2));
      stencil_.emplace_back(nearest, 1.0);
      offsets_.push_back(stencil_.size());
      continue;
    }
    // Least-squares gradient of S over its face neighbours: ∇φ = G⁺ Σ_N w d_N (φ_N − φ_S),
    // G = Σ_N w d_N d_Nᵀ, w = 1/|d|²; so φ(x) = φ_S + Σ_N c_N (φ_N − φ_S).
    const Vec3 &xs = m.cell_centre(s);
    std::vector<std::pair<Index, Vec3>> nbrs;
    Mat3 g = Mat3::Zero();
    for (const Index f : m.cell_faces(s)) {
      if (f >= m.n_internal_faces())
        continue;
      const Index n = m.owner(f) == s ? m.neighbour(f) : m.owner(f);
      const Vec3 d = m.cell_centre(n) - xs;
      const double w = 1.0 / d.squaredNorm();
      g += w * d * d.transpose();
      nbrs.emplace_back(n, w * d);
    }
    const Vec3 dx = x - xs;
    Vec3 gx = Vec3::Zero(); // G⁺ (x − x_S)
    if (!nbrs.empty() && dx.squaredNorm() > 0.0) {
      const Eigen::SelfAdjointEigenSolver<Mat3> eig(g);
      const Vec3 &lambda = eig.eigenvalues();
      const double top = lambda.cwiseAbs().maxCoeff();
      for (int k = 0; k < 3; ++k) {
        if (lambda[k] > 1e-9 * top) {
          const Vec3 v = eig.eigenvectors().col(k);
          gx += (v.dot(dx) / lambda[k]) * v;
        }
      }
    }
    double sum = 0.0;
    const std::size_t first = stencil_.size();
    stencil_.emplace_back(s, 1.0);
    for (const auto &[n, wd] : nbrs) {
      const double c = wd.dot(gx);
      stencil_.emplace_back(n, c);
      sum += c;
    }
    stencil_[first].second = 1.0 - sum;
    offsets_.push_back(stencil_.size());
  }
}

std::vector<double> FieldMapper::map(std::span<const double> v) const {
  std::vector<double> out(n_targets(), 0.0);
  for (std::size_t i = 0; i < out.size(); ++i) {
    // φ_S + Σ c_N (φ_N − φ_S): differences, so that x = x_S and constant fields are exact.
    const Index s = stencil_[offsets_[i]].first;
    double value = v[uz(s)];
    for (std::size_t k = offsets_[i] + 1; k < offsets_[i + 1]; ++k)
      value += stencil_[k].second * (v[uz(stencil_[k].first)] - v[uz(s)]);
    out[i] = value;
  }
  return out;
}

std::vector<Vec3> FieldMapper::map(std::span<const Vec3> v) const {
  std::vector<Vec3> out(n_targets(), Vec3::Zero());
  for (std::size_t i = 0; i < out.size(); ++i) {
    const Index s = stencil_[offsets_[i]].first;
    Vec3 value = v[uz(s)];
    for (std::size_t k = offsets_[i] + 1; k < offsets_[i + 1]; ++k)
      value += stencil_[k].second * (v[uz(stencil_[k].first)] - v[uz(s)]);
    out[i] = value;
  }
  return out;
}

} // namespace vtank::flow
