#include "vtank/mesh/mesh_quality.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

namespace vtank::mesh {
namespace {

std::size_t uz(Index i) { return static_cast<std::size_t>(i); }

double angle_deg(const Vec3 &a, const Vec3 &b) {
  const double c = a.dot(b) / std::max(a.norm() * b.norm(), 1e-300);
  return std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / std::numbers::pi;
}

std::string at(const Vec3 &x) {
  std::ostringstream s;
  s << "(" << x.x() << " " << x.y() << " " << x.z() << ")";
  return s.str();
}

// Collects messages of one kind, keeping the first `limit` and counting the rest.
struct Messages {
  Messages(std::vector<std::string> &o, std::size_t l, const char *w) : out(o), limit(l), what(w) {}
  std::vector<std::string> &out;
  std::size_t limit;
  std::size_t count = 0;
  const char *what;
  void add(const std::string &m) {
    if (count++ < limit) {
      out.push_back(m);
    }
  }
  ~Messages() {
    if (count > limit) {
      out.push_back("... " + std::to_string(count - limit) + " more " + what);
    }
  }
  Messages(const Messages &) = delete;
  Messages &operator=(const Messages &) = delete;
};

void classify_cells(const PolyMesh &m, QualityReport &r) {
  for (Index c = 0; c < m.n_cells(); ++c) {
    int tri = 0;
    int quad = 0;
    int other = 0;
    for (Index f : m.cell_faces(c)) {
      const auto n = m.face_points(f).size();
      tri += n == 3 ? 1 : 0;
      quad += n == 4 ? 1 : 0;
      other += n > 4 ? 1 : 0;
    }
    if (other == 0 && tri == 0 && quad == 6) {
      ++r.n_hexahedra;
    } else if (other == 0 && tri == 2 && quad == 3) {
      ++r.n_prisms;
    } else if (other == 0 && tri == 4 && quad == 1) {
      ++r.n_pyramids;
    } else if (other == 0 && tri == 4 && quad == 0) {
      ++r.n_tetrahedra;
    } else {
      ++r.n_polyhedra;
    }
  }
}

} // namespace

QualityReport check_mesh_quality(const PolyMesh &m, std::size_t max_messages) {
  QualityReport r;
  r.n_points = m.n_points();
  r.n_faces = m.n_faces();
  r.n_internal_faces = m.n_internal_faces();
  r.n_cells = m.n_cells();
  classify_cells(m, r);

  // Solution directions: those not normal to an empty patch (checkMesh's meshD).
  std::array<bool, 3> solved{true, true, true};
  for (const auto &p : m.patches()) {
    if (p.type == "empty" && p.size > 0) {
      Index axis = 0;
      m.face_area(p.start).cwiseAbs().maxCoeff(&axis);
      solved[uz(axis)] = false;
    }
  }
  r.n_empty_directions = static_cast<Index>(std::count(solved.begin(), solved.end(), false));

  {
    Messages volume_errors{r.errors, max_messages, "cells with non-positive volume"};
    Messages open_errors{r.errors, max_messages, "open cells"};
    r.min_volume = 1e300;
    r.max_volume = -1e300;
    for (Index c = 0; c < m.n_cells(); ++c) {
      const double v = m.cell_volume(c);
      r.total_volume += v;
      if (v < r.min_volume) {
        r.min_volume = v;
        r.min_volume_cell = c;
      }
      r.max_volume = std::max(r.max_volume, v);
      Vec3 closed = Vec3::Zero();
      Vec3 mag = Vec3::Zero();
      double sum_mag = 0.0;
      for (Index f : m.cell_faces(c)) {
        closed += (m.owner(f) == c ? 1.0 : -1.0) * m.face_area(f);
        mag += m.face_area(f).cwiseAbs();
        sum_mag += m.face_area_magnitude(f);
      }
      const double openness = closed.norm() / std::max(sum_mag, 1e-300);
      r.max_cell_openness = std::max(r.max_cell_openness, openness);
      if (openness > 1e-6) {
        open_errors.add(
            "cell " + std::to_string(c) + " at " + at(m.cell_centre(c)) +
            " is open: |sum of face area vectors| / total face area = " + std::to_string(openness));
      }
      if (!(v > 0.0)) {
        volume_errors.add("cell " + std::to_string(c) + " at " + at(m.cell_centre(c)) + " has " +
                          (v == 0.0 ? "zero" : "negative") + " volume " + std::to_string(v) +
                          " m^3 (inverted or degenerate cell)");
      }
      double lo = 1e300;
      double hi = 0.0;
      for (std::size_t d = 0; d < 3; ++d) {
        if (solved[d]) {
          lo = std::min(lo, mag[static_cast<Index>(d)]);
          hi = std::max(hi, mag[static_cast<Index>(d)]);
        }
      }
      double aspect = hi / (lo + 1e-300);
      if (r.n_empty_directions == 0) {
        aspect = std::max(aspect, mag.sum() / (6.0 * std::pow(std::max(v, 1e-300), 2.0 / 3.0)));
      }
      if (aspect > r.max_aspect_ratio) {
        r.max_aspect_ratio = aspect;
        r.max_aspect_ratio_cell = c;
      }
    }
  }

  {
    Messages pyramid_errors{r.errors, max_messages, "inverted face pyramids"};
    double sum_cos = 0.0;
    for (Index f = 0; f < m.n_faces(); ++f) {
      const Vec3 &sf = m.face_area(f);
      const Vec3 &cf = m.face_centre(f);
      const Index o = m.owner(f);
      const Vec3 cpf = cf - m.cell_centre(o);
      Vec3 d;
      if (f < m.n_internal_faces()) {
        d = m.cell_centre(m.neighbour(f)) - m.cell_centre(o);
        const double non_ortho = angle_deg(d, sf);
        // checkMesh's average is the angle of the mean cosine.
        sum_cos += d.dot(sf) / std::max(d.norm() * m.face_area_magnitude(f), 1e-300);
        if (non_ortho > r.max_non_orthogonality_deg) {
          r.max_non_orthogonality_deg = non_ortho;
          r.max_non_orthogonality_face = f;
        }
        if (sf.dot(cf - m.cell_centre(m.neighbour(f))) >= 0.0) {
          pyramid_errors.add("face " + std::to_string(f) + " at " + at(cf) +
                             ": inverted pyramid on neighbour cell " +
                             std::to_string(m.neighbour(f)));
        }
      } else {
        const Vec3 n = sf / std::max(m.face_area_magnitude(f), 1e-300);
        d = n.dot(cpf) * n;
      }
      if (sf.dot(cpf) <= 0.0) {
        pyramid_errors.add("face " + std::to_string(f) + " at " + at(cf) +
                           ": inverted pyramid on owner cell " + std::to_string(o));
      }
      // checkMesh (OpenFOAM >= 2.3) skewness: the offset of the face centre from where the
      // centre-to-centre line crosses the face, normalised by the face's extent in that
      // direction (at least 0.2 |d|, boundary 0.4 |d| with d twice the wall distance).
      const double denom = sf.dot(d);
      const Vec3 sv = cpf - (std::abs(denom) > 1e-300 ? sf.dot(cpf) / denom : 0.0) * d;
      const Vec3 sv_hat = sv / (sv.norm() + 1e-150);
      const auto face_pts = m.face_points(f);
      double extent = (f < m.n_internal_faces() ? 0.2 : 0.4) * d.norm() + 1e-150;
      for (Index p : face_pts) {
        extent = std::max(extent, std::abs(sv_hat.dot(m.point(p) - cf)));
      }
      const double skew = sv.norm() / extent;
      if (skew > r.max_skewness) {
        r.max_skewness = skew;
        r.max_skewness_face = f;
      }
      const auto pts = m.face_points(f);
      for (std::size_t i = 0; i < pts.size() && pts.size() > 3; ++i) {
        const Vec3 &a = m.point(pts[i]);
        const Vec3 &b = m.point(pts[(i + 1) % pts.size()]);
        const Vec3 tri = (b - a).cross(cf - a);
        if (tri.norm() > 1e-300) {
          const double warp = angle_deg(tri, sf);
          if (warp > r.max_face_warp_deg) {
            r.max_face_warp_deg = warp;
            r.max_face_warp_face = f;
          }
        }
      }
    }
    if (m.n_internal_faces() > 0) {
      r.average_non_orthogonality_deg =
          std::acos(std::min(1.0, sum_cos / m.n_internal_faces())) * 180.0 / std::numbers::pi;
    }
  }

  {
    Messages duplicate_errors{r.errors, max_messages, "duplicate faces"};
    // Faces bucketed by their smallest point; equal point sets can only meet in one bucket.
    std::vector<std::vector<Index>> keys(uz(m.n_faces()));
    std::vector<Index> start(uz(m.n_points()) + 1, 0);
    for (Index f = 0; f < m.n_faces(); ++f) {
      const auto pts = m.face_points(f);
      keys[uz(f)].assign(pts.begin(), pts.end());
      std::sort(keys[uz(f)].begin(), keys[uz(f)].end());
      ++start[uz(keys[uz(f)].front()) + 1];
    }
    for (std::size_t p = 1; p < start.size(); ++p) {
      start[p] += start[p - 1];
    }
    std::vector<Index> bucket(uz(m.n_faces()));
    std::vector<Index> fill(start.begin(), start.end() - 1);
    for (Index f = 0; f < m.n_faces(); ++f) {
      bucket[uz(fill[uz(keys[uz(f)].front())]++)] = f;
    }
    for (std::size_t p = 0; p + 1 < start.size(); ++p) {
      for (Index i = start[p]; i < start[p + 1]; ++i) {
        for (Index j = i + 1; j < start[p + 1]; ++j) {
          const Index a = std::min(bucket[uz(i)], bucket[uz(j)]);
          const Index b = std::max(bucket[uz(i)], bucket[uz(j)]);
          if (keys[uz(a)] == keys[uz(b)]) {
            duplicate_errors.add("faces " + std::to_string(a) + " and " + std::to_string(b) +
                                 " at " + at(m.face_centre(b)) +
                                 " have the same points (duplicate face)");
          }
        }
      }
    }
  }
  if (r.max_non_orthogonality_deg > 50.0) {
    r.warnings.push_back("non-orthogonality " + std::to_string(r.max_non_orthogonality_deg) +
                         " deg at face " + std::to_string(r.max_non_orthogonality_face) +
                         " exceeds 50 deg");
  }
  if (r.max_aspect_ratio > 20.0) {
    r.warnings.push_back("aspect ratio " + std::to_string(r.max_aspect_ratio) + " at cell " +
                         std::to_string(r.max_aspect_ratio_cell) + " exceeds 20");
  }
  if (r.max_face_warp_deg > 50.0) {
    r.warnings.push_back("face warp " + std::to_string(r.max_face_warp_deg) + " deg at face " +
                         std::to_string(r.max_face_warp_face) + " exceeds 50 deg");
  }
  if (r.max_skewness > 4.0) { // checkMesh's limit
    r.warnings.push_back("skewness " + std::to_string(r.max_skewness) + " at face " +
                         std::to_string(r.max_skewness_face) + " exceeds 4");
  }
  return r;
}

std::string format_quality_report(const QualityReport &r) {
  std::ostringstream s;
  s.precision(6);
  s << "Mesh stats\n"
    << "  points:            " << r.n_points << "\n"
    << "  faces:             " << r.n_faces << "\n"
    << "  internal faces:    " << r.n_internal_faces << "\n"
    << "  cells:             " << r.n_cells << "\n"
    << "  hexahedra " << r.n_hexahedra << ", prisms " << r.n_prisms << ", pyramids " << r.n_pyramids
    << ", tetrahedra " << r.n_tetrahedra << ", polyhedra " << r.n_polyhedra << "\n"
    << (r.n_empty_directions > 0 ? "  2-D (empty patches)\n" : "") << "Geometry\n"
    << "  total volume:      " << r.total_volume << " m^3\n"
    << "  min / max volume:  " << r.min_volume << " (cell " << r.min_volume_cell << ") / "
    << r.max_volume << " m^3\n"
    << "  non-orthogonality: max " << r.max_non_orthogonality_deg << " deg (face "
    << r.max_non_orthogonality_face << "), average " << r.average_non_orthogonality_deg << " deg\n"
    << "  skewness:          max " << r.max_skewness << " (face " << r.max_skewness_face << ")\n"
    << "  aspect ratio:      max " << r.max_aspect_ratio << " (cell " << r.max_aspect_ratio_cell
    << ")\n"
    << "  face warp:         max " << r.max_face_warp_deg << " deg"
    << (r.max_face_warp_face >= 0 ? " (face " + std::to_string(r.max_face_warp_face) + ")" : "")
    << "\n"
    << "  cell openness:     max " << r.max_cell_openness << "\n";
  for (const auto &w : r.warnings) {
    s << "warning: " << w << "\n";
  }
  for (const auto &e : r.errors) {
    s << "error: " << e << "\n";
  }
  s << (r.ok() ? "Mesh OK.\n" : "Mesh has " + std::to_string(r.errors.size()) + " error(s).\n");
  return s.str();
}

} // namespace vtank::mesh
