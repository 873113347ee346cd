// Gradient operators: exact for linear fields (least squares on any mesh, Gauss on Cartesian),
// second order for smooth fields on smooth meshes, limiters create no new extrema.
#include "mms.hpp"

#include <gtest/gtest.h>

namespace vtank::fv::test {
namespace {

ScalarField sampled(const FvMesh &fv, const std::function<double(const Vec3 &)> &f) {
  ScalarField phi(fv, "phi");
  const auto &m = fv.mesh();
  for (Index c = 0; c < m.n_total_cells(); ++c)
    phi[c] = f(m.cell_centre(c));
  phi.set_all_conditions([&] {
    return std::make_unique<FixedValue<double>>(
        PatchValue<double>::Function([f](const Vec3 &x, double) { return f(x); }));
  });
  phi.correct_boundary_conditions(0.0);
  return phi;
}

double max_gradient_error(const FvMesh &fv, const std::vector<Vec3> &g, const Vec3 &exact) {
  double e = 0.0;
  for (Index c = 0; c < fv.n_cells(); ++c)
    e = std::max(e, (g[static_cast<std::size_t>(c)] - exact).norm());
  return e;
}

TEST(Gradient, LeastSquaresExactForLinearFieldsOnAnyMesh) {
  const Vec3 a(0.7, -1.3, 2.1);
  for (auto kind :
       {MeshKind::distorted, MeshKind::tetrahedral, MeshKind::polyhedral, MeshKind::dual}) {
    const auto m = unit_cube(kind, 4);
    FvMesh fv(m);
    const auto phi = sampled(fv, [&](const Vec3 &x) { return 3.0 + a.dot(x); });
    const auto g = gradient(phi, GradientScheme::parse("least_squares"));
    EXPECT_LT(max_gradient_error(fv, g, a), 1e-10) << to_string(kind);
  }
}

// The split-hex checkerboard puts the line PN of every coarse–fine face off the face centre
// (by h/6 per tangential direction): plain Gauss linear is not even consistent there (O(1) error
// for linear φ), the skewness-corrected Gauss gradient is exact for linear φ on every mesh with
// planar faces (on warped faces x_f S_f is not the face integral of x: the random-distorted
// hexahedra and median duals keep an O(1) error for any Gauss gradient; least squares is exact
// there).
std::vector<std::pair<std::string, mesh::PolyMesh>> planar_faced_meshes() {
  std::vector<std::pair<std::string, mesh::PolyMesh>> out;
  out.emplace_back("tetrahedral", unit_cube(MeshKind::tetrahedral, 4));
  out.emplace_back("polyhedral", unit_cube(MeshKind::polyhedral, 4));
  out.emplace_back("polyhedral slab",
                   mesh::checkerboard_polyhedral_slab(Vec3::Zero(), Vec3(1.0, 1.0, 0.1), {5, 4}));
  return out;
}

TEST(Gradient, GaussSkewCorrectedExactForLinearFieldsOnPlanarFacedMeshes) {
  const Vec3 a(0.7, -1.3, 2.1);
  for (const auto &[name, m] : planar_faced_meshes()) {
    FvMesh fv(m);
    const auto phi = sampled(fv, [&](const Vec3 &x) { return 3.0 + a.dot(x); });
    const auto g = gradient(phi, GradientScheme::parse("gauss_skew_corrected"));
    EXPECT_LT(max_gradient_error(fv, g, a), 1e-10) << name;
    EXPECT_GT(max_gradient_error(fv, gradient(phi, GradientScheme::parse("gauss_linear")), a), 1e-3)
        << name << ": skewed, plain Gauss linear is not exact";
    std::vector<Vec3> u(phi.values().size());
    for (std::size_t c = 0; c < u.size(); ++c)
      u[c] = Vec3(phi.values()[c], 2.0 * phi.values()[c], -phi.values()[c]);
    std::vector<Vec3> ub(static_cast<std::size_t>(m.n_boundary_faces()));
    for (Index f = m.n_internal_faces(); f < m.n_faces(); ++f) {
      const double v = phi.boundary_value(f);
      ub[static_cast<std::size_t>(f - m.n_internal_faces())] = Vec3(v, 2.0 * v, -v);
    }
    const auto gu = gradient_of(fv, std::span<const Vec3>(u), std::span<const Vec3>(ub),
                                GradientScheme::parse("gauss_skew_corrected"));
    double e = 0.0;
    for (Index c = 0; c < m.n_cells(); ++c) {
      const auto &G = gu[static_cast<std::size_t>(c)];
      e = std::max({e, (G.row(0).transpose() - a).norm(), (G.row(1).transpose() - 2.0 * a).norm(),
                    (G.row(2).transpose() + a).norm()});
    }
    EXPECT_LT(e, 1e-10) << name << " (vector gradient)";
  }
  const auto m = unit_cube(MeshKind::polyhedral, 4);
  FvMesh fv(m);
  const auto phi = sampled(fv, [&](const Vec3 &x) { return 3.0 + a.dot(x); });
  EXPECT_GT(max_gradient_error(fv, gradient(phi, GradientScheme::parse("gauss_linear")), a), 0.1)
      << "plain Gauss linear should be inconsistent on the checkerboard";
}

TEST(Gradient, GaussLinearExactForLinearFieldsOnCartesian) {
  const Vec3 a(0.7, -1.3, 2.1);
  const auto m = mesh::box_mesh(Vec3::Zero(), Vec3(2.0, 1.0, 0.5), {6, 5, 4});
  FvMesh fv(m);
  const auto phi = sampled(fv, [&](const Vec3 &x) { return 3.0 + a.dot(x); });
  EXPECT_LT(max_gradient_error(fv, gradient(phi, GradientScheme::parse("gauss_linear")), a), 1e-10);
}

/// L2 gradient error over a fixed interior region (cell centres in [0.2, 0.8]³, the same region on
/// cells on every uniform grid here) and over the cells with a boundary face.
std::pair<double, double> gradient_l2(const mesh::PolyMesh &m, const char *scheme) {
  const Manufactured ms;
  FvMesh fv(m);
  const auto phi = sampled(fv, [&](const Vec3 &x) { return ms.phi(x); });
  const auto g = gradient(phi, GradientScheme::parse(scheme));
  std::vector<char> at_wall(static_cast<std::size_t>(m.n_cells()), 0);
  for (Index f = m.n_internal_faces(); f < m.n_faces(); ++f)
    at_wall[static_cast<std::size_t>(m.owner(f))] = 1;
  auto err = [&](bool wall) {
    return l2_error(fv, [&](Index c) {
      const Vec3 &x = m.cell_centre(c);
      const bool inside = x.minCoeff() > 0.25 && x.maxCoeff() < 0.75;
      if (wall ? at_wall[static_cast<std::size_t>(c)] == 0 : !inside)
        return 0.0;
      return (g[static_cast<std::size_t>(c)] - ms.grad(m.cell_centre(c))).norm();
    });
  };
  return {err(false), err(true)};
}

// Smooth meshes: uniform and graded boxes. Interior cells: second order. Cells at the boundary
// see a one-sided stencil (face value at h/2, neighbour at h) and are first order, as in every
// cell-centred Gauss or least-squares gradient.
TEST(Gradient, SecondOrderOnSmoothMeshes) {
  for (const char *scheme : {"gauss_linear", "gauss_skew_corrected", "least_squares"}) {
    for (double grading : {1.0, 3.0}) {
      const auto coarse = mesh::box_mesh(Vec3::Zero(), Vec3::Ones(), {8, 8, 8},
                                         mesh::CellKind::hexahedra, {grading, 1.0, 1.0 / grading});
      const auto fine = mesh::box_mesh(Vec3::Zero(), Vec3::Ones(), {16, 16, 16},
                                       mesh::CellKind::hexahedra, {grading, 1.0, 1.0 / grading});
      const auto [e1, b1] = gradient_l2(coarse, scheme);
      const auto [e2, b2] = gradient_l2(fine, scheme);
      const double p = std::log2(e1 / e2), pb = std::log2(b1 / b2);
      std::printf("[grad] %-13s grading %.0f  interior L2 %.3e -> %.3e order %.3f; boundary "
                  "cells order %.3f\n",
                  scheme, grading, e1, e2, p, pb);
      EXPECT_GE(p, 1.9) << scheme << " grading " << grading;
      EXPECT_GE(pb, 0.9) << scheme << " grading " << grading;
    }
  }
}

TEST(Gradient, CellLimiterCreatesNoNewExtrema) {
  const auto m = unit_cube(MeshKind::distorted, 8);
  FvMesh fv(m);
  const auto phi =
      sampled(fv, [](const Vec3 &x) { return x.x() + 0.3 * x.y() > 0.55 ? 1.0 : 0.0; });
  for (const char *scheme : {"cell_limited least_squares 1", "face_limited gauss_linear 1"}) {
    const auto g = gradient(phi, GradientScheme::parse(scheme));
    const auto ug = gradient(phi, GradientScheme::parse("least_squares"));
    double overshoot = 0.0, unlimited = 0.0;
    for (Index c = 0; c < m.n_cells(); ++c) {
      for (Index f : m.cell_faces(c)) {
        const Vec3 d = m.face_centre(f) - m.cell_centre(c);
        const double v = phi[c] + g[static_cast<std::size_t>(c)].dot(d);
        const double vu = phi[c] + ug[static_cast<std::size_t>(c)].dot(d);
        overshoot = std::max({overshoot, v - 1.0, -v});
        unlimited = std::max({unlimited, vu - 1.0, -vu});
      }
    }
    EXPECT_LT(overshoot, 1e-12) << scheme;
    EXPECT_GT(unlimited, 0.05) << "the unlimited gradient should overshoot here";
  }
}

// The gradients skip the faces of empty patches and add φ_P Σ S_empty per cell instead: the same
// as the Gauss and least-squares sums over every face with the owner's value on the empty ones,
// on one-layer slabs (front and back cancel) and on slabs split across their thickness (they do
// not), for a field that varies in z as well.
TEST(Gradient, EmptyFacesCountWithTheOwnerValue) {
  for (const Index layers : {1, 2, 3}) {
    const auto m = mesh::box_mesh(Vec3::Zero(), Vec3(1.0, 0.8, 0.2), {6, 5, layers},
                                  mesh::CellKind::hexahedra, {1.6, 0.6, 1.3}, true);
    const FvMesh fv(m);
    // One layer: front and back cancel (to rounding; exactly zero sums are not kept at all);
    // more layers: they do not.
    if (layers > 1) {
      ASSERT_FALSE(fv.empty_area_sums().empty());
    }
    for (std::size_t c = 0; layers == 1 && c < fv.empty_area_sums().size(); ++c)
      ASSERT_LT(fv.empty_area_sums()[c].norm(), 1e-14) << c;
    const auto phi = sampled(fv, [](const Vec3 &x) {
      return std::sin(3.0 * x.x()) + x.y() * x.y() + 4.0 * x.z() * x.x();
    });
    std::vector<Vec3> gauss(static_cast<std::size_t>(m.n_cells()), Vec3::Zero());
    std::vector<Vec3> lsq_rhs = gauss;
    for (Index f = 0; f < m.n_faces(); ++f) {
      const Index o = m.owner(f), n = fv.nbr(f);
      const auto uo = static_cast<std::size_t>(o);
      if (n >= 0) {
        const auto un = static_cast<std::size_t>(n);
        const double w = fv.weight(f);
        const Vec3 flux = (w * phi[o] + (1.0 - w) * phi[n]) * m.face_area(f);
        gauss[uo] += flux;
        gauss[un] -= flux;
        const Vec3 d = m.cell_centre(n) - m.cell_centre(o);
        lsq_rhs[uo] += (phi[n] - phi[o]) / d.squaredNorm() * d;
        lsq_rhs[un] += (phi[n] - phi[o]) / d.squaredNorm() * d;
      } else {
        gauss[uo] += phi.boundary_value(f) * m.face_area(f);
        const Vec3 d = m.face_centre(f) - m.cell_centre(o);
        lsq_rhs[uo] += (phi.boundary_value(f) - phi[o]) / d.squaredNorm() * d;
      }
    }
    const auto g_gauss = gradient(phi, GradientScheme::parse("gauss_linear"));
    const auto g_lsq = gradient(phi, GradientScheme::parse("least_squares"));
    const auto &inverse = fv.least_squares_inverse();
    double e_gauss = 0.0, e_lsq = 0.0;
    for (Index c = 0; c < m.n_cells(); ++c) {
      const auto uc = static_cast<std::size_t>(c);
      e_gauss = std::max(e_gauss, (g_gauss[uc] - gauss[uc] / m.cell_volume(c)).norm());
      e_lsq = std::max(e_lsq, (g_lsq[uc] - inverse[uc] * lsq_rhs[uc]).norm());
    }
    EXPECT_LT(e_gauss, 1e-12) << layers << " layers";
    EXPECT_LT(e_lsq, 1e-12) << layers << " layers";
  }
}

TEST(Gradient, SchemeNamesAreChecked) {
  EXPECT_THROW((void)GradientScheme::parse("gauss"), InputError);
  EXPECT_THROW((void)GradientScheme::parse("cell_limited least_squares"), InputError);
  EXPECT_THROW((void)GradientScheme::parse("cell_limited least_squares 2"), InputError);
  const auto s = GradientScheme::parse("face_limited gauss_linear 0.5");
  EXPECT_EQ(s.limiter, GradientScheme::Limiter::face);
  EXPECT_EQ(s.method, GradientScheme::Method::gauss_linear);
  EXPECT_DOUBLE_EQ(s.k, 0.5);
  EXPECT_EQ(GradientScheme::parse("gauss_skew_corrected").method,
            GradientScheme::Method::gauss_skew_corrected);
}

} // namespace
} // namespace vtank::fv::test
