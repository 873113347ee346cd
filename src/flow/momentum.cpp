// Momentum predictor and the H/A operator of the pressure–velocity coupling.
#include "vtank/core/error.hpp"
#include "vtank/flow/solver_impl.hpp"

#include <algorithm>
#include <cstring>
#include <span>

namespace vtank::flow {
namespace {

std::size_t uz(Index i) { return static_cast<std::size_t>(i); }

} // namespace

void IncompressibleSolver::Impl::update_face_kinds() {
  using detail::FaceFluxKind;
  const auto &m = fv->mesh();
  const auto of = detail::boundary_of_patch(*fv, boundaries);
  bool fixes_p = false;
  for (Index pi = 0; pi < static_cast<Index>(m.patches().size()); ++pi) {
    const auto &patch = m.patches()[uz(pi)];
    for (Index f = patch.start; f < patch.end(); ++f) {
      auto &k = face_kind[uz(f - m.n_internal_faces())];
      if (of[uz(pi)] < 0) {
        k = FaceFluxKind::none;
        continue;
      }
      switch (boundaries[uz(of[uz(pi)])].type) {
      case FlowBoundaryType::velocity_inlet:
        k = FaceFluxKind::fixed;
        break;
      case FlowBoundaryType::pressure_outlet:
        k = FaceFluxKind::pressure;
        break;
      case FlowBoundaryType::far_field:
        k = flux[uz(f)] >= 0.0 ? FaceFluxKind::pressure : FaceFluxKind::fixed;
        break;
      default:
        k = FaceFluxKind::none;
      }
      fixes_p = fixes_p || k == FaceFluxKind::pressure;
    }
  }
  p_fixed_level = fv->global_sum(fixes_p ? 1.0 : 0.0) > 0.0;
}

void IncompressibleSolver::Impl::keep_grad_p_source() {
  const auto &m = fv->mesh();
  const auto nt = uz(m.n_total_cells());
  grad_p_source.resize(nt + uz(m.n_boundary_faces()));
  std::copy(p.values().begin(), p.values().begin() + static_cast<long>(nt), grad_p_source.begin());
  for (Index f = m.n_internal_faces(); f < m.n_faces(); ++f)
    grad_p_source[nt + uz(f - m.n_internal_faces())] = p.boundary_value(f);
}

bool IncompressibleSolver::Impl::grad_p_current() const {
  const auto &m = fv->mesh();
  const auto nt = uz(m.n_total_cells());
  if (grad_p.size() != nt || grad_p_source.size() != nt + uz(m.n_boundary_faces()))
    return false;
  // Bit patterns, not values (−0 ≠ +0, NaN = NaN): the gradient is a function of exactly these.
  bool same = std::memcmp(grad_p_source.data(), p.values().data(), nt * sizeof(double)) == 0;
  for (Index f = m.n_internal_faces(); same && f < m.n_faces(); ++f) {
    same = std::memcmp(&grad_p_source[nt + uz(f - m.n_internal_faces())], &p.boundary_value(f),
                       sizeof(double)) == 0;
  }
  // Every rank decides alike (the gradient's halo exchange is collective).
  return fv->global_sum(same ? 0.0 : 1.0) == 0.0;
}

std::pair<double, int> IncompressibleSolver::Impl::momentum(double alpha, bool solve) {
  const auto &m = fv->mesh();
  const auto nc = uz(m.n_cells());
  if (!steady)
    flux_prev = flux; // steady: F_prev is read from flux itself (see predict_flux)
  // Assembled in place (transient: into the kept matrix; steady runs release it in
  // predict_flux); ∇u is computed once for the convection correction and the non-orthogonal
  // laplacian correction (the two schemes name the same gradient, see the constructor).
  // The off-diagonals live in u_matrix (one copy, the one the U solves use) when every face has
  // its own matrix entries.
  u_eqn = nullptr;
  if (!u_eqn_store) {
    u_eqn_store = fv->one_entry_per_face() ? std::make_unique<fv::FvMatrix<Vec3>>(u, u_matrix)
                                           : std::make_unique<fv::FvMatrix<Vec3>>(u);
  } else {
    u_eqn_store->set_zero();
  }
  auto &eqn = *u_eqn_store;
  eqn.assembled_components = solve_component; // a 2-D mesh's out-of-plane u is not solved
  {
    const bool lap_grad = laplacian.correction != fv::LaplacianScheme::Correction::uncorrected;
    std::vector<Mat3> grad_u;
    if (convection->needs_gradient() || lap_grad)
      grad_u = fv::gradient(u, gradient, solve_component); // its rows the equation assembles
    fvm::add_div(eqn, flux, *convection, grad_u);
    if (lap_grad && laplacian.gradient != gradient)
      grad_u = fv::gradient(u, laplacian.gradient, solve_component);
    fvm::add_laplacian(eqn, -nu, laplacian, grad_u); // − ∫ ν ∇²u dV, into eqn
  }
  // Allocated after ∇u is freed (steady runs release them in predict_flux).
  u_prev.assign(u.values().begin(), u.values().end());
  a_diag.resize(nc);
  a_core.resize(nc);
  // Relaxation of the whole A_P = diag + mean(boundary diag) of the steady part:
  // A ← A/α, b += (1 − α)/α A u_prev, so that V/A scales exactly with α (consistent
  // Rhie–Chow, see docs/flow-methods.md).
  const auto bcells = fv->boundary_cells();
  std::size_t j = 0;
  for (std::size_t c = 0; c < nc; ++c) {
    double bd_mean = 0.0; // boundary_diag is zero away from boundary_cells()
    if (j < bcells.size() && uz(bcells[j]) == c)
      bd_mean = eqn.boundary_diag[j++].mean();
    const double a1 = eqn.diag[c] + bd_mean;
    const double extra = a1 * (1.0 / alpha - 1.0);
    eqn.diag[c] += extra;
    eqn.source[c] += extra * u_prev[c];
    a_core[c] = a1 + extra;
    a_diag[c] = a_core[c];
  }
  if (!steady) {
    const auto k = time.coefficients();
    eqn += fvm::ddt(time, u);
    for (std::size_t c = 0; c < nc; ++c)
      a_diag[c] += k.c0 * m.cell_volume(static_cast<Index>(c));
  }
  alpha_u_used = alpha;
  p_matrix_current = false;
  u_eqn = u_eqn_store.get();
  if (!solve)
    return {0.0, 0};
  if (!grad_p_current())
    grad_p = fv::gradient(p, gradient);
  std::vector<double>().swap(grad_p_source);
  if (!u_eqn->shares_off_diag()) {
    u_matrix.set_zero();
    for (std::size_t i = 0; i < u_eqn->n_off_diag(); ++i)
      u_matrix.add_face(static_cast<Index>(i), u_eqn->upper(i), u_eqn->lower(i));
  }
  // The three components in one call (symgs: one pass over the matrix for all of them,
  // bit-identical to three solves); diagonal and right side 3 per cell, u solved in place.
  std::vector<double> diag3(3 * nc), b3(3 * nc);
  std::size_t jb = 0;
  for (std::size_t c = 0; c < nc; ++c) {
    const auto ci = static_cast<Index>(c);
    Vec3 bd = Vec3::Zero();
    if (jb < bcells.size() && uz(bcells[jb]) == c)
      bd = u_eqn->boundary_diag[jb++];
    for (int k = 0; k < 3; ++k) {
      diag3[3 * c + uz(k)] = u_eqn->diag[c] + bd[k];
      b3[3 * c + uz(k)] = u_eqn->source[c][k] - m.cell_volume(ci) * grad_p[c][k];
    }
  }
  const std::span<double> x3(reinterpret_cast<double *>(u.values().data()), 3 * nc);
  const auto reps = u_solver.solve_components(u_matrix, diag3, b3, x3, solve_component, "U");
  double res = 0.0;
  int iters = 0;
  for (int k = 0; k < 3; ++k) {
    if (!solve_component[uz(k)])
      continue; // the empty direction of a 2-D mesh
    const auto &rep = reps[uz(k)];
    if (!std::isfinite(rep.initial_residual))
      throw RunError("momentum: non-finite residual");
    res = std::max(res, rep.initial_residual);
    iters += rep.iterations;
  }
  u.correct_boundary_conditions(u.time());
  return {res, iters};
}

} // namespace vtank::flow
