#include "vtank/fv/gradient.hpp"

#include "vtank/core/error.hpp"

#include <algorithm>
#include <limits>
#include <sstream>

namespace vtank::fv {
namespace {

std::size_t uz(Index i) { return static_cast<std::size_t>(i); }

/// Calls fn(f) for every face but those of empty patches, in face order. An empty face's value
/// is its owner's: it adds nothing to a least-squares sum, and φ_P Σ S_empty to a Gauss sum
/// (add_empty_faces), so the gradients need not visit the half of a 2-D mesh's faces they are.
template <class F> void for_each_non_empty_face(const FvMesh &fv, F &&fn) {
  for (const auto &[first, end] : fv.non_empty_face_ranges()) {
    for (Index f = first; f < end; ++f)
      fn(f);
  }
}

/// The empty faces' part of a Gauss sum, φ_P Σ S_empty, for scalar and vector cell values.
void add_empty_faces(const FvMesh &fv, std::span<const double> cells, std::vector<Vec3> &g) {
  const auto &area = fv.empty_area_sums();
  for (std::size_t c = 0; c < area.size(); ++c)
    g[c] += cells[c] * area[c];
}
void add_empty_faces(const FvMesh &fv, std::span<const Vec3> cells, std::vector<Mat3> &g,
                     const std::array<bool, 3> &rows) {
  const auto &area = fv.empty_area_sums();
  for (std::size_t c = 0; c < area.size(); ++c) {
    for (int k = 0; k < 3; ++k) {
      if (rows[uz(k)])
        g[c].row(k) += (cells[c][k] * area[c]).transpose();
    }
  }
}

/// Face partner position and value for the gradient stencils: coupled faces use the neighbour
/// cell, boundary faces their face centre and value.
struct Partner {
  Vec3 x;
  double value;
};

template <class F>
void for_each_partner(const FvMesh &fv, Index f, std::span<const double> cells,
                      std::span<const double> boundary, F &&fn) {
  const auto &m = fv.mesh();
  const Index n = fv.nbr(f);
  const Index o = m.owner(f);
  if (n >= 0) {
    fn(o, Partner{m.cell_centre(n), cells[uz(n)]});
    if (n < m.n_cells())
      fn(n, Partner{m.cell_centre(o), cells[uz(o)]});
  } else {
    fn(o, Partner{m.face_centre(f), boundary[uz(f - m.n_internal_faces())]});
  }
}

/// Gauss sum g = Σ_f φ_f S_f / V with linear face values φ_f = w φ_P + (1 − w) φ_N; with
/// least-squares cell gradients `ls` (halos included; empty: none) the face value is moved from
/// x_f' to the face centre, + (w ∇φ_P + (1 − w) ∇φ_N)·(x_f − x_f') (gauss_skew_corrected).
void gauss_sum(const FvMesh &fv, std::span<const double> cells, std::span<const double> boundary,
               std::span<const Vec3> ls, std::vector<Vec3> &g) {
  const auto &m = fv.mesh();
  const bool corrected = !ls.empty();
  for_each_non_empty_face(fv, [&](Index f) {
    const Index o = m.owner(f), n = fv.nbr(f);
    double phi_f = 0.0;
    if (n >= 0) {
      const double w = fv.weight(f);
      phi_f = w * cells[uz(o)] + (1.0 - w) * cells[uz(n)];
      if (corrected)
        phi_f += (w * ls[uz(o)] + (1.0 - w) * ls[uz(n)]).dot(fv.skew(f));
    } else {
      phi_f = boundary[uz(f - m.n_internal_faces())];
    }
    const Vec3 flux = phi_f * m.face_area(f);
    g[uz(o)] += flux;
    if (n >= 0 && n < m.n_cells())
      g[uz(n)] -= flux;
  });
  add_empty_faces(fv, cells, g);
  for (Index c = 0; c < m.n_cells(); ++c)
    g[uz(c)] /= m.cell_volume(c);
}

void gauss_linear(const FvMesh &fv, std::span<const double> cells, std::span<const double> boundary,
                  std::vector<Vec3> &g) {
  gauss_sum(fv, cells, boundary, {}, g);
}

void least_squares(const FvMesh &fv, std::span<const double> cells,
                   std::span<const double> boundary, std::vector<Vec3> &g);

/// Gauss with skewness-corrected linear face values, φ_f = w φ_P + (1 − w) φ_N +
/// (w ∇φ_P + (1 − w) ∇φ_N)·(x_f − x_f') with least-squares cell gradients (Ferziger & Perić 2002,
/// §8.6; Jasak 1996, §3.3.1.3): the face value is then second order at the face centre on skewed
/// meshes (split-hex faces, hanging faces), so the Gauss sum is exact for linear φ on any mesh
/// (plain Gauss linear has an O(1) error there).
void gauss_skew_corrected(const FvMesh &fv, std::span<const double> cells,
                          std::span<const double> boundary, std::vector<Vec3> &g) {
  std::vector<Vec3> ls(g.size(), Vec3::Zero());
  least_squares(fv, cells, boundary, ls);
  fv.exchange(std::span<double>(ls.data()->data(), ls.size() * 3), 3);
  gauss_sum(fv, cells, boundary, ls, g);
}

void least_squares(const FvMesh &fv, std::span<const double> cells,
                   std::span<const double> boundary, std::vector<Vec3> &g) {
  const auto &m = fv.mesh();
  const auto &inverse = fv.least_squares_inverse();
  for_each_non_empty_face(fv, [&](Index f) {
    for_each_partner(fv, f, cells, boundary, [&](Index c, const Partner &p) {
      const Vec3 d = p.x - m.cell_centre(c);
      const double w = 1.0 / d.squaredNorm();
      g[uz(c)] += w * (p.value - cells[uz(c)]) * d;
    });
  });
  for (Index c = 0; c < m.n_cells(); ++c)
    g[uz(c)] = inverse[uz(c)] * g[uz(c)];
}

void limit(const FvMesh &fv, std::span<const double> cells, std::span<const double> boundary,
           const GradientScheme &s, std::vector<Vec3> &g) {
  const auto &m = fv.mesh();
  const double expand = s.k > 0.0 ? 1.0 / s.k - 1.0 : std::numeric_limits<double>::infinity();
  if (s.k <= 0.0)
    return;
  std::vector<double> lim(uz(m.n_cells()), 1.0);
  auto apply = [&](Index c, double extrapolated, double lo, double hi) {
    const double range = hi - lo;
    hi += expand * range;
    lo -= expand * range;
    const double max_d = hi - cells[uz(c)], min_d = lo - cells[uz(c)];
    double r = 1.0;
    if (extrapolated > max_d + 1e-300)
      r = max_d / extrapolated;
    else if (extrapolated < min_d - 1e-300)
      r = min_d / extrapolated;
    lim[uz(c)] = std::min(lim[uz(c)], std::max(r, 0.0));
  };
  if (s.limiter == GradientScheme::Limiter::cell) {
    std::vector<double> lo(cells.begin(), cells.begin() + m.n_cells());
    std::vector<double> hi = lo;
    for (Index f = 0; f < m.n_faces(); ++f) {
      for_each_partner(fv, f, cells, boundary, [&](Index c, const Partner &p) {
        lo[uz(c)] = std::min(lo[uz(c)], p.value);
        hi[uz(c)] = std::max(hi[uz(c)], p.value);
      });
    }
    for (Index f = 0; f < m.n_faces(); ++f) {
      for (Index c : {m.owner(f), fv.nbr(f)}) {
        if (c < 0 || c >= m.n_cells())
          continue;
        apply(c, g[uz(c)].dot(m.face_centre(f) - m.cell_centre(c)), lo[uz(c)], hi[uz(c)]);
      }
    }
  } else {
    for (Index f = 0; f < m.n_faces(); ++f) {
      for_each_partner(fv, f, cells, boundary, [&](Index c, const Partner &p) {
        const double a = cells[uz(c)];
        apply(c, g[uz(c)].dot(m.face_centre(f) - m.cell_centre(c)), std::min(a, p.value),
              std::max(a, p.value));
      });
    }
  }
  for (Index c = 0; c < m.n_cells(); ++c)
    g[uz(c)] *= lim[uz(c)];
}

/// Unlimited least squares of three components at once: one pass over the faces, no
/// per-component copies. Same operations per component as least_squares(), so the result equals
/// three scalar gradients bit for bit.
std::vector<Mat3> least_squares_vector(const FvMesh &fv, std::span<const Vec3> cells,
                                       std::span<const Vec3> boundary,
                                       const std::array<bool, 3> &rows) {
  const auto &m = fv.mesh();
  const auto &inverse = fv.least_squares_inverse();
  std::vector<Mat3> g(cells.size(), Mat3::Zero()); // column k: the right side of component k
  auto add = [&](Index c, const Vec3 &x, const Vec3 &value) {
    const Vec3 d = x - m.cell_centre(c);
    const double w = 1.0 / d.squaredNorm();
    for (int k = 0; k < 3; ++k) {
      if (rows[uz(k)])
        g[uz(c)].col(k) += w * (value[k] - cells[uz(c)][k]) * d;
    }
  };
  for_each_non_empty_face(fv, [&](Index f) {
    const Index n = fv.nbr(f), o = m.owner(f);
    if (n >= 0) {
      add(o, m.cell_centre(n), cells[uz(n)]);
      if (n < m.n_cells())
        add(n, m.cell_centre(o), cells[uz(o)]);
    } else {
      add(o, m.face_centre(f), boundary[uz(f - m.n_internal_faces())]);
    }
  });
  for (Index c = 0; c < m.n_cells(); ++c) {
    Mat3 r = Mat3::Zero();
    for (int k = 0; k < 3; ++k) {
      if (!rows[uz(k)])
        continue;
      const Vec3 rhs = g[uz(c)].col(k);
      const Vec3 gk = inverse[uz(c)] * rhs;
      r.row(k) = gk.transpose();
    }
    g[uz(c)] = r;
  }
  fv.exchange(std::span<double>(g.data()->data(), g.size() * 9), 9);
  return g;
}

/// Unlimited Gauss-linear gradient of three components in one face pass; the same operations per
/// component as gauss_linear(), so equal to three scalar gradients bit for bit.
std::vector<Mat3> gauss_linear_vector(const FvMesh &fv, std::span<const Vec3> cells,
                                      std::span<const Vec3> boundary,
                                      const std::array<bool, 3> &rows) {
  const auto &m = fv.mesh();
  std::vector<Mat3> g(cells.size(), Mat3::Zero());
  for_each_non_empty_face(fv, [&](Index f) {
    const Index o = m.owner(f), n = fv.nbr(f);
    const Vec3 &s = m.face_area(f);
    for (int k = 0; k < 3; ++k) {
      if (!rows[uz(k)])
        continue;
      double phi_f = 0.0;
      if (n >= 0) {
        const double w = fv.weight(f);
        phi_f = w * cells[uz(o)][k] + (1.0 - w) * cells[uz(n)][k];
      } else {
        phi_f = boundary[uz(f - m.n_internal_faces())][k];
      }
      const Vec3 flux = phi_f * s;
      g[uz(o)].row(k) += flux.transpose();
      if (n >= 0 && n < m.n_cells())
        g[uz(n)].row(k) -= flux.transpose();
    }
  });
  add_empty_faces(fv, cells, g, rows);
  for (Index c = 0; c < m.n_cells(); ++c)
    g[uz(c)] /= m.cell_volume(c);
  fv.exchange(std::span<double>(g.data()->data(), g.size() * 9), 9);
  return g;
}

/// gauss_skew_corrected() of three components: least-squares gradients (one pass) for the
/// skewness correction, then one Gauss pass.
std::vector<Mat3> gauss_skew_corrected_vector(const FvMesh &fv, std::span<const Vec3> cells,
                                              std::span<const Vec3> boundary,
                                              const std::array<bool, 3> &rows) {
  const auto &m = fv.mesh();
  const std::vector<Mat3> ls = least_squares_vector(fv, cells, boundary, rows);
  std::vector<Mat3> g(cells.size(), Mat3::Zero());
  for_each_non_empty_face(fv, [&](Index f) {
    const Index o = m.owner(f), n = fv.nbr(f);
    Vec3 phi_f;
    if (n >= 0) {
      const double w = fv.weight(f);
      phi_f = w * cells[uz(o)] + (1.0 - w) * cells[uz(n)] +
              (w * ls[uz(o)] + (1.0 - w) * ls[uz(n)]) * fv.skew(f);
    } else {
      phi_f = boundary[uz(f - m.n_internal_faces())];
    }
    const Mat3 flux = phi_f * m.face_area(f).transpose();
    g[uz(o)] += flux;
    if (n >= 0 && n < m.n_cells())
      g[uz(n)] -= flux;
  });
  add_empty_faces(fv, cells, g, rows);
  for (Index c = 0; c < m.n_cells(); ++c) {
    g[uz(c)] /= m.cell_volume(c);
    for (int k = 0; k < 3; ++k) {
      if (!rows[uz(k)])
        g[uz(c)].row(k).setZero(); // computed with the others in one product, not wanted
    }
  }
  fv.exchange(std::span<double>(g.data()->data(), g.size() * 9), 9);
  return g;
}

} // namespace

GradientScheme GradientScheme::parse(std::string_view spec) {
  std::istringstream in{std::string(spec)};
  std::string first, method;
  in >> first;
  GradientScheme s;
  auto fail = [&]() -> GradientScheme {
    throw InputError("unknown gradient scheme '" + std::string(spec) +
                     "' (valid: gauss_linear, gauss_skew_corrected, least_squares, "
                     "cell_limited <method> <k>, "
                     "face_limited <method> <k>)");
  };
  if (first == "cell_limited" || first == "face_limited") {
    s.limiter = first == "cell_limited" ? Limiter::cell : Limiter::face;
    if (!(in >> method >> s.k) || s.k < 0.0 || s.k > 1.0)
      return fail();
  } else {
    method = first;
  }
  std::string rest;
  if (in >> rest)
    return fail();
  if (method == "gauss_linear")
    s.method = Method::gauss_linear;
  else if (method == "gauss_skew_corrected")
    s.method = Method::gauss_skew_corrected;
  else if (method == "least_squares")
    s.method = Method::least_squares;
  else
    return fail();
  return s;
}

std::vector<Vec3> gradient_of(const FvMesh &fv, std::span<const double> cells,
                              std::span<const double> boundary, const GradientScheme &s) {
  std::vector<Vec3> g(uz(fv.n_total_cells()), Vec3::Zero());
  switch (s.method) {
  case GradientScheme::Method::gauss_linear:
    gauss_linear(fv, cells, boundary, g);
    break;
  case GradientScheme::Method::gauss_skew_corrected:
    gauss_skew_corrected(fv, cells, boundary, g);
    break;
  case GradientScheme::Method::least_squares:
    least_squares(fv, cells, boundary, g);
    break;
  }
  if (s.limiter != GradientScheme::Limiter::none)
    limit(fv, cells, boundary, s, g);
  fv.exchange(std::span<double>(g.data()->data(), g.size() * 3), 3);
  return g;
}

template <>
std::vector<Vec3> gradient<double>(const VolField<double> &phi, const GradientScheme &s) {
  const auto &m = phi.fv_mesh().mesh();
  std::vector<double> b(uz(m.n_boundary_faces()));
  for (Index f = m.n_internal_faces(); f < m.n_faces(); ++f) {
    b[uz(f - m.n_internal_faces())] = phi.boundary_value(f);
  }
  return gradient_of(phi.fv_mesh(), phi.values(), b, s);
}

std::vector<Mat3> gradient_of(const FvMesh &fv, std::span<const Vec3> cells,
                              std::span<const Vec3> boundary, const GradientScheme &s,
                              std::array<bool, 3> rows) {
  if (s.limiter == GradientScheme::Limiter::none) {
    switch (s.method) {
    case GradientScheme::Method::least_squares:
      return least_squares_vector(fv, cells, boundary, rows);
    case GradientScheme::Method::gauss_skew_corrected:
      return gauss_skew_corrected_vector(fv, cells, boundary, rows);
    case GradientScheme::Method::gauss_linear:
      break;
    }
    return gauss_linear_vector(fv, cells, boundary, rows);
  }
  std::vector<Mat3> g(cells.size(), Mat3::Zero());
  std::vector<double> ck(cells.size()), bk(boundary.size());
  for (int k = 0; k < 3; ++k) {
    if (!rows[uz(k)])
      continue;
    for (std::size_t c = 0; c < cells.size(); ++c)
      ck[c] = cells[c][k];
    for (std::size_t j = 0; j < boundary.size(); ++j)
      bk[j] = boundary[j][k];
    const auto gk = gradient_of(fv, ck, bk, s);
    for (std::size_t c = 0; c < cells.size(); ++c)
      g[c].row(k) = gk[c].transpose();
  }
  return g;
}

template <> std::vector<Mat3> gradient<Vec3>(const VolField<Vec3> &u, const GradientScheme &s) {
  return gradient(u, s, {true, true, true});
}

std::vector<Mat3> gradient(const VolField<Vec3> &u, const GradientScheme &s,
                           std::array<bool, 3> rows) {
  const auto &m = u.fv_mesh().mesh();
  std::vector<Vec3> b(uz(m.n_boundary_faces()));
  for (Index f = m.n_internal_faces(); f < m.n_faces(); ++f)
    b[uz(f - m.n_internal_faces())] = u.boundary_value(f);
  return gradient_of(u.fv_mesh(), u.values(), b, s, rows);
}

} // namespace vtank::fv
