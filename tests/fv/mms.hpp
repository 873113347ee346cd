#pragma once
// Manufactured solution for steady convection–diffusion tests:
//   ∇·(u φ) − Γ ∇²φ = q,  φ = 1 + sin(a x + 0.3) cos(b y − 0.2) exp(c z), u constant.
#include "vtank/core/error.hpp"
#include "vtank/fv/fvc.hpp"
#include "vtank/linalg/linear_solver.hpp"
#include "vtank/mesh/block_mesh.hpp"
#include "vtank/mesh/polyhedral_mesh.hpp"

#include <cmath>
#include <cstdio>
#include <functional>
#include <ostream>
#include <string>

#include <gtest/gtest.h>

namespace vtank::fv::test {

struct Manufactured {
  double a = 1.2, b = 0.9, c = 0.6, gamma = 0.1;
  Vec3 u{1.0, 0.5, 0.25};
  [[nodiscard]] double phi(const Vec3 &x) const {
    return 1.0 + std::sin(a * x.x() + 0.3) * std::cos(b * x.y() - 0.2) * std::exp(c * x.z());
  }
  [[nodiscard]] Vec3 grad(const Vec3 &x) const {
    const double s = std::sin(a * x.x() + 0.3), co = std::cos(b * x.y() - 0.2),
                 e = std::exp(c * x.z());
    return {a * std::cos(a * x.x() + 0.3) * co * e, -b * s * std::sin(b * x.y() - 0.2) * e,
            c * s * co * e};
  }
  [[nodiscard]] double laplacian(const Vec3 &x) const {
    return (c * c - a * a - b * b) * (phi(x) - 1.0);
  }
  [[nodiscard]] double source(const Vec3 &x) const { return u.dot(grad(x)) - gamma * laplacian(x); }
};

enum class MeshKind { cartesian, distorted, tetrahedral, polyhedral, dual };

inline std::string to_string(MeshKind k) {
  switch (k) {
  case MeshKind::cartesian:
    return "cartesian";
  case MeshKind::distorted:
    return "distorted";
  case MeshKind::tetrahedral:
    return "tetrahedral";
  case MeshKind::polyhedral:
    return "polyhedral";
  case MeshKind::dual:
    return "dual";
  }
  return "?";
}

/// Unit-cube meshes of the given kind with n intervals per direction.
inline mesh::PolyMesh unit_cube(MeshKind kind, Index n) {
  const Vec3 lo = Vec3::Zero(), hi = Vec3::Ones();
  switch (kind) {
  case MeshKind::cartesian:
    return mesh::box_mesh(lo, hi, {n, n, n});
  case MeshKind::distorted:
    return mesh::distort_mesh(mesh::box_mesh(lo, hi, {n, n, n}), 0.15, 12345u);
  case MeshKind::tetrahedral:
    return mesh::box_mesh(lo, hi, {n, n, n}, mesh::CellKind::tetrahedra);
  case MeshKind::polyhedral:
    return mesh::checkerboard_polyhedral_box(lo, hi, {n, n, n});
  case MeshKind::dual:
    return mesh::median_dual_box(lo, hi, {n, n, n});
  }
  return {};
}

/// Volume-weighted RMS over the owned cells of all ranks.
inline double l2_error(const FvMesh &fv, const std::function<double(Index)> &err) {
  const auto &m = fv.mesh();
  double s = 0.0, v = 0.0;
  for (Index c = 0; c < m.n_cells(); ++c) {
    s += err(c) * err(c) * m.cell_volume(c);
    v += m.cell_volume(c);
  }
  return std::sqrt(fv.global_sum(s) / fv.global_sum(v));
}

/// Mean cell size (V/N)^(1/3) over all ranks.
inline double cell_size(const FvMesh &fv) {
  const auto &m = fv.mesh();
  double v = 0.0;
  for (Index c = 0; c < m.n_cells(); ++c)
    v += m.cell_volume(c);
  return std::cbrt(fv.global_sum(v) / fv.global_sum(static_cast<double>(m.n_cells())));
}

struct MmsResult {
  double h = 0.0, error = 0.0;
  int outer_iterations = 0;
};

/// Solves the manufactured problem with Dirichlet values on every patch; outer (deferred
/// correction / non-orthogonal) iterations until the linear solver's initial residual < 1e-10.
inline MmsResult solve_mms(const mesh::PolyMesh &m, const std::string &scheme,
                           const Manufactured &ms = {}, std::vector<double> *solution = nullptr,
                           const std::string &gradient = "least_squares") {
  FvMesh fv(m);
  ScalarField phi(fv, "phi", 1.0);
  phi.set_all_conditions([&] {
    return std::make_unique<FixedValue<double>>(
        PatchValue<double>::Function([&ms](const Vec3 &x, double) { return ms.phi(x); }));
  });
  phi.correct_boundary_conditions(0.0);
  const auto flux = fvc::flux(fv, [&ms](const Vec3 &) { return ms.u; });
  std::vector<double> q(static_cast<std::size_t>(m.n_total_cells()));
  for (Index c = 0; c < m.n_cells(); ++c)
    q[static_cast<std::size_t>(c)] = ms.source(m.cell_centre(c));
  const auto conv = make_convection_scheme(scheme);
  const auto grad = GradientScheme::parse(gradient);
  const auto lap = LaplacianScheme::parse("corrected", gradient);
  linalg::SolverOptions o = linalg::SolverOptions::asymmetric_default();
  o.tolerance = 1e-13;
  o.rel_tol = 0.0;
  linalg::LinearSolver solver(o);
  MmsResult r;
  for (r.outer_iterations = 1; r.outer_iterations <= 300; ++r.outer_iterations) {
    auto eqn = fvm::div(flux, phi, *conv, grad) - fvm::laplacian(ms.gamma, phi, lap) == q;
    const auto rep = eqn.solve(solver);
    if (rep[0].initial_residual < 1e-10)
      break;
  }
  if (solution)
    *solution = phi.values();
  r.h = cell_size(fv);
  r.error = l2_error(fv, [&](Index c) { return phi[c] - ms.phi(m.cell_centre(c)); });
  return r;
}

inline double order(const MmsResult &coarse, const MmsResult &fine) {
  return std::log(coarse.error / fine.error) / std::log(coarse.h / fine.h);
}

struct OrderCase {
  MeshKind mesh;
  const char *scheme;
  Index n_coarse, n_fine;
  double min_order, max_order;
};

inline void PrintTo(const OrderCase &c, std::ostream *os) {
  *os << to_string(c.mesh) << "/" << c.scheme << "/" << c.n_coarse << "-" << c.n_fine;
}

inline void check_order(const OrderCase &c) {
  const auto coarse = solve_mms(unit_cube(c.mesh, c.n_coarse), c.scheme);
  const auto fine = solve_mms(unit_cube(c.mesh, c.n_fine), c.scheme);
  const double p = order(coarse, fine);
  std::printf("[mms] %-11s %-14s h %.4f -> %.4f  L2 %.3e -> %.3e  order %.3f (outer %d, %d)\n",
              to_string(c.mesh).c_str(), c.scheme, coarse.h, fine.h, coarse.error, fine.error, p,
              coarse.outer_iterations, fine.outer_iterations);
  EXPECT_GE(p, c.min_order);
  EXPECT_LE(p, c.max_order);
  EXPECT_LT(fine.outer_iterations, 300) << "outer iterations did not converge";
}

} // namespace vtank::fv::test
