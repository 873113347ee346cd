// Pressure corrector: Rhie–Chow face fluxes, the pressure equation ∇·((V/A)_f ∇p) = ∇·F*, the
// conservative flux and velocity corrections.
#include "vtank/core/error.hpp"
#include "vtank/flow/solver_impl.hpp"

#include <algorithm>
#include <cmath>

namespace vtank::flow {
namespace {

std::size_t uz(Index i) { return static_cast<std::size_t>(i); }

} // namespace

std::pair<double, int> IncompressibleSolver::Impl::pressure_corrector(double relax_p, bool simplec,
                                                                      bool u_boundaries) {
  using detail::FaceFluxKind;
  const auto &m = fv->mesh();
  const auto nc = uz(m.n_cells());
  const Index nif = m.n_internal_faces();
  predict_flux(simplec);
  for (Index f = nif; f < m.n_faces(); ++f) {
    if (fv->nbr(f) >= 0)
      continue;
    const auto kind = face_kind[uz(f - nif)];
    if (kind == FaceFluxKind::fixed)
      flux[uz(f)] = u.boundary_value(f).dot(m.face_area(f));
    else if (kind == FaceFluxKind::none)
      flux[uz(f)] = 0.0;
  }
  // Σ_f F*_f per cell (into rhs_base, faces in index order) and the pressure matrix (negated
  // Laplacian, positive definite) with (V/A)_f, assembled once per momentum matrix (the PISO
  // correctors and non-orthogonal passes reuse it and its preconditioner). Internal faces
  // (coupled_faces() begins with them, in order) do both in one loop; each sum keeps its order.
  const auto faces = fv->coupled_faces();
  const bool assemble = !p_matrix_current;
  std::fill(rhs_base.begin(), rhs_base.end(), 0.0);
  if (assemble)
    p_matrix.set_zero();
  auto matrix_face = [&](std::size_t i) {
    const Index f = faces[i], o = m.owner(f), n = fv->nbr(f);
    const double coef = rau_face[uz(f)] * m.face_area_magnitude(f) * fv->delta_coeff(f);
    p_matrix.add_face(static_cast<Index>(i), -coef, -coef);
    p_matrix.add_diag(o, coef);
    if (n < m.n_cells())
      p_matrix.add_diag(n, coef);
  };
  for (Index f = 0; f < nif; ++f) {
    rhs_base[uz(m.owner(f))] += flux[uz(f)];
    rhs_base[uz(m.neighbour(f))] -= flux[uz(f)];
    if (assemble)
      matrix_face(uz(f));
  }
  for (Index f = nif; f < m.n_faces(); ++f) {
    rhs_base[uz(m.owner(f))] += flux[uz(f)];
    const Index n = fv->nbr(f);
    if (n >= 0 && n < m.n_cells())
      rhs_base[uz(n)] -= flux[uz(f)];
  }
  if (assemble) {
    for (std::size_t i = uz(nif); i < faces.size(); ++i)
      matrix_face(i); // processor faces
  }
  std::fill(b_work.begin(), b_work.end(), 0.0);
  for (Index f = nif; f < m.n_faces(); ++f) {
    if (fv->nbr(f) >= 0 || face_kind[uz(f - nif)] != FaceFluxKind::pressure)
      continue;
    const auto &c = p.coeffs(f);
    const double gs = rau_face[uz(f)] * m.face_area_magnitude(f);
    if (assemble)
      p_matrix.add_diag(m.owner(f), -gs * c.gi);
    b_work[uz(m.owner(f))] += gs * c.gb;
  }
  if (!p_fixed_level && ref_cell >= 0) {
    // Half of the (doubled) diagonal pins the level: +d (p − p_current) at the reference cell.
    if (assemble)
      p_matrix.add_diag(ref_cell, p_matrix.diag(ref_cell));
    b_work[uz(ref_cell)] += 0.5 * p_matrix.diag(ref_cell) * p[ref_cell];
  }
  p_matrix_current = true;
  for (std::size_t c = 0; c < nc; ++c)
    rhs_base[c] = b_work[c] - rhs_base[c];
  std::vector<double> p_start; // p before the corrector: SIMPLE's explicit relaxation only
  if (relax_p < 1.0)
    p_start.assign(p.values().begin(), p.values().begin() + static_cast<long>(nc));
  double res0 = 0.0;
  int iters = 0;
  // ∇p of the explicit non-orthogonal part: on the first pass p is the p of grad_p (momentum
  // predictor or previous corrector), so with equal schemes that gradient is reused.
  std::vector<Vec3> gcorr_own;
  const std::vector<Vec3> *gc = &gcorr_own;
  const bool reuse_grad = laplacian.gradient == gradient;
  const int n_passes = orthogonal ? 1 : settings.n_nonorth_correctors + 1;
  for (int pass = 0; pass < n_passes; ++pass) {
    // Right side: Σ_f (V/A)_f (∇p)_f·k_f − Σ_f F*_f (the negated balance, explicit part).
    std::copy(rhs_base.begin(), rhs_base.end(), b_work.begin());
    if (!orthogonal) {
      if (pass == 0 && reuse_grad) {
        gc = &grad_p;
      } else {
        gcorr_own = fv::gradient(p, laplacian.gradient);
        gc = &gcorr_own;
      }
      const auto &gcorr = *gc;
      for (std::size_t i = 0; i < faces.size(); ++i) {
        const Index f = faces[i], o = m.owner(f), n = fv->nbr(f);
        const double w = fv->weight(f);
        const double corr =
            rau_face[uz(f)] * (w * gcorr[uz(o)] + (1.0 - w) * gcorr[uz(n)]).dot(fv->correction(f));
        b_work[uz(o)] += corr;
        if (n < m.n_cells())
          b_work[uz(n)] -= corr;
      }
      for (Index f = nif; f < m.n_faces(); ++f) {
        if (fv->nbr(f) >= 0 || face_kind[uz(f - nif)] != FaceFluxKind::pressure)
          continue;
        const auto &c = p.coeffs(f);
        b_work[uz(m.owner(f))] +=
            rau_face[uz(f)] * c.fraction * gcorr[uz(m.owner(f))].dot(fv->correction(f));
      }
    }
    for (std::size_t c = 0; c < nc; ++c)
      x_work[c] = p[static_cast<Index>(c)];
    const auto rep = p_solver.solve(p_matrix, b_work, x_work, "p");
    if (!std::isfinite(rep.initial_residual))
      throw RunError("pressure: non-finite residual");
    if (pass == 0)
      res0 = rep.initial_residual;
    iters += rep.iterations;
    for (std::size_t c = 0; c < nc; ++c)
      p[static_cast<Index>(c)] = x_work[c];
    if (!p_fixed_level) {
      // Closed domain: shift to p = p_ref at the reference cell (fluxes see differences only).
      const double shift =
          fv->global_sum(ref_cell >= 0 ? settings.reference_pressure - p[ref_cell] : 0.0);
      for (std::size_t c = 0; c < nc; ++c)
        p[static_cast<Index>(c)] += shift;
    }
    p.correct_boundary_conditions(p.time());
  }
  // Conservative flux F = F* − (V/A)_f (∇p)_f·S with the same discrete operator as the matrix.
  const auto &gcorr = *gc;
  for (std::size_t i = 0; i < faces.size(); ++i) {
    const Index f = faces[i], o = m.owner(f), n = fv->nbr(f);
    const double coef = rau_face[uz(f)] * m.face_area_magnitude(f) * fv->delta_coeff(f);
    double dp = coef * (p[n] - p[o]);
    if (!orthogonal) {
      const double w = fv->weight(f);
      dp += rau_face[uz(f)] * (w * gcorr[uz(o)] + (1.0 - w) * gcorr[uz(n)]).dot(fv->correction(f));
    }
    flux[uz(f)] -= dp;
  }
  for (Index f = nif; f < m.n_faces(); ++f) {
    if (fv->nbr(f) >= 0 || face_kind[uz(f - nif)] != FaceFluxKind::pressure)
      continue;
    const auto &c = p.coeffs(f);
    const Index o = m.owner(f);
    double g = c.gi * p[o] + c.gb;
    double dp = rau_face[uz(f)] * m.face_area_magnitude(f) * g;
    if (!orthogonal)
      dp += rau_face[uz(f)] * c.fraction * gcorr[uz(o)].dot(fv->correction(f));
    flux[uz(f)] -= dp;
  }
  // Explicit pressure relaxation (SIMPLE), then u = H/A − (V/A) ∇p.
  if (relax_p < 1.0) {
    for (std::size_t c = 0; c < nc; ++c) {
      const auto ci = static_cast<Index>(c);
      p[ci] = p_start[c] + relax_p * (p[ci] - p_start[c]);
    }
    p.correct_boundary_conditions(p.time());
  }
  grad_p = fv::gradient(p, gradient);
  keep_grad_p_source();
  // The empty direction of a 2-D mesh keeps its value, as in the momentum solve (H/A and ∇p
  // need not vanish there on a mesh that is not exactly planar, and u_z would drift).
  for (std::size_t c = 0; c < nc; ++c) {
    const Vec3 corrected = hbya[c] - rau[c] * grad_p[c];
    for (int k = 0; k < 3; ++k) {
      if (solve_component[uz(k)])
        u[static_cast<Index>(c)][k] = corrected[k];
    }
  }
  if (u_boundaries)
    u.correct_boundary_conditions(u.time());
  if (steady) {
    // One corrector per SIMPLE iteration: H/A, V/A and (V/A)_f are rebuilt by the next
    // predict_flux, so they are not kept through the momentum assembly (56 B per cell).
    std::vector<Vec3>().swap(hbya);
    std::vector<double>().swap(rau);
    std::vector<double>().swap(rau_face);
    // ∇p is kept for the next momentum predictor (reused there if p is unchanged): alive
    // through the momentum assembly, which is below the pressure solve's peak.
  }
  return {res0, iters};
}

} // namespace vtank::flow
