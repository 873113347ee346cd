// Predicted face fluxes of the pressure–velocity coupling: Rhie–Chow interpolation made
// consistent with under-relaxation and the time term (docs/flow-methods.md, eqs. (8)–(10)).
#include "vtank/flow/solver_impl.hpp"

#include <algorithm>
#include <span>

namespace vtank::flow {
namespace {

std::size_t uz(Index i) { return static_cast<std::size_t>(i); }

std::span<double> doubles(std::vector<Vec3> &v) {
  return {reinterpret_cast<double *>(v.data()), v.size() * 3};
}

} // namespace

void IncompressibleSolver::Impl::predict_flux(bool simplec) {
  const auto &m = fv->mesh();
  const auto nc = uz(m.n_cells());
  const auto &eq = *u_eqn;
  const auto &x = u.values();
  const auto nt = uz(m.n_total_cells());
  // Per-corrector arrays (steady runs release them after the corrector, see pressure_corrector).
  if (hbya.size() != nt)
    hbya.assign(nt, Vec3::Zero());
  // H(u) = b − Σ_N a_N u_N − (a_bd − mean a_bd) ⊙ u_P (everything but the pressure gradient).
  const auto bcells = fv->boundary_cells();
  std::size_t j = 0;
  for (std::size_t c = 0; c < nc; ++c) {
    Vec3 bd = Vec3::Zero(); // boundary_diag is zero away from boundary_cells()
    if (j < bcells.size() && uz(bcells[j]) == c)
      bd = eq.boundary_diag[j++];
    hbya[c] = eq.source[c] - (bd - Vec3::Constant(bd.mean())).cwiseProduct(x[c]);
  }
  // With SIMPLEC's Σ_N a_N per cell (into b_work) in the same face loop (separate sums, each in
  // face order as before).
  const auto faces = fv->coupled_faces();
  if (simplec)
    std::fill(b_work.begin(), b_work.end(), 0.0);
  for (std::size_t i = 0; i < faces.size(); ++i) {
    const Index o = m.owner(faces[i]), n = fv->nbr(faces[i]);
    const double up = eq.upper(i);
    hbya[uz(o)] -= up * x[uz(n)];
    if (simplec)
      b_work[uz(o)] += up;
    if (n < m.n_cells()) {
      const double lo = eq.lower(i);
      hbya[uz(n)] -= lo * x[uz(o)];
      if (simplec)
        b_work[uz(n)] += lo;
    }
  }
  if (steady) {
    // The momentum matrix is not used again this iteration (one corrector): released before
    // the face arrays, the skewness gradient and the pressure solve (≈ 100 B per cell).
    u_eqn = nullptr;
    u_eqn_store.reset();
  }
  if (rau.size() != nt) {
    rau.assign(nt, 0.0);
    rau_face.assign(uz(m.n_faces()), 0.0);
  }
  const bool consistent = settings.consistent_rhie_chow;
  const fv::TimeState::Coefficients k =
      steady ? fv::TimeState::Coefficients{0.0, 0.0, 0.0} : time.coefficients();
  const double ra = 1.0 - alpha_u_used;
  const std::vector<Vec3> *uo = steady ? nullptr : &u.old_time(1);
  const std::vector<Vec3> *uoo = steady ? nullptr : &u.old_time(2);
  // Cell values interpolated to the faces, incl. halos: H_c/A_c and V/A_c (consistent) or H/A
  // and V/A (plain) [m/s, s]. Temporaries of this step (not alive during the linear solves).
  std::vector<Vec3> face_h(nt, Vec3::Zero());
  std::vector<double> face_r(nt, 0.0);
  for (std::size_t c = 0; c < nc; ++c) {
    const double v = m.cell_volume(static_cast<Index>(c));
    rau[c] = v / a_diag[c];
    if (consistent) {
      // H_c/A_c: the steady part of the relaxed equation (no time source, no relaxation
      // source (1 − α) A_c u_prev).
      Vec3 hc = hbya[c] - (ra * a_core[c]) * u_prev[c];
      if (uo)
        hc += v * (k.c1 * (*uo)[c] + k.c2 * (*uoo)[c]);
      face_h[c] = hc / a_core[c];
      face_r[c] = v / a_core[c];
    }
    hbya[c] /= a_diag[c];
    if (!consistent) {
      face_h[c] = hbya[c];
      face_r[c] = rau[c];
    }
  }
  // SIMPLEC (Van Doormaal & Raithby 1984): the pressure equation and the velocity correction
  // use r̃ = V/(A − ΣH) (bounded below by simplec_floor A, default 5 %, where outflow through
  // fixed-value faces makes A − ΣH small). The predicted flux gets (r̃_f − r_f)(∇p°)_f·S, with the
  // same face gradient as the pressure equation, so that the converged flux, and hence u and p, are
  // SIMPLE's.
  if (simplec) {
    for (std::size_t c = 0; c < nc; ++c) {
      const double den = std::max(a_diag[c] + b_work[c], settings.simplec_floor * a_diag[c]);
      const double rt = m.cell_volume(static_cast<Index>(c)) / den;
      hbya[c] += (rt - rau[c]) * grad_p[c];
      rau[c] = rt; // from here on rau is r̃ (the correctors and simplec_face_shift use it)
    }
  }
  if (steady) {
    // u_prev and A (with and without the time term) are set again by the next momentum
    // predictor: not kept through the pressure solve (40 B per cell).
    std::vector<Vec3>().swap(u_prev);
    std::vector<double>().swap(a_diag);
    std::vector<double>().swap(a_core);
  }
  fv->exchange(rau, 1);
  fv->exchange(doubles(hbya), 3);
  fv->exchange(face_r, 1);
  fv->exchange(doubles(face_h), 3);
  // Steady runs have one corrector per momentum predictor, so F_prev is still in flux (each
  // face's F_prev is read before its F* is written); PISO/PIMPLE keep a copy.
  const fv::FaceScalars &f_prev = steady ? flux : flux_prev;
  // F* = [(H_c/A_c)_f·S + (1 − α) F_prev − r_f (c1 F° + c2 F°°)] / (1 + c0 r_f), r = V/A_c;
  // the pressure equation then uses r_f/(1 + c0 r_f) (≈ (V/A)_f).
  const auto predict = [&](Index f, double rf, double hf) {
    if (!consistent) {
      flux[uz(f)] = hf;
      rau_face[uz(f)] = rf;
      return;
    }
    double fs = hf;
    if (ra > 0.0)
      fs += ra * f_prev[uz(f)];
    if (uo)
      fs -= rf * (k.c1 * flux_old[uz(f)] + k.c2 * flux_old_old[uz(f)]);
    const double den = 1.0 + k.c0 * rf;
    flux[uz(f)] = fs / den;
    rau_face[uz(f)] = rf / den;
  };
  // Skewed faces: (H_c/A_c)_f gets the skewness correction (w ∇h_P + (1 − w) ∇h_N)·(x_f − x_f'),
  // x_f' where the line PN crosses the face, so that it is exact for linear fields.
  // One three-component gradient (row d = ∇ of component d), bit-identical to three scalar ones.
  std::vector<Mat3> gh;
  if (skewed) {
    const Index nb = m.n_boundary_faces();
    std::vector<Vec3> bvals(uz(nb));
    for (Index jf = 0; jf < nb; ++jf)
      bvals[uz(jf)] = face_h[uz(m.owner(m.n_internal_faces() + jf))];
    // Rows of the solved components (2-D: the out-of-plane one meets S_z = 0 on every face).
    gh = fv::gradient_of(*fv, std::span<const Vec3>(face_h.data(), uz(m.n_total_cells())), bvals,
                         gradient, solve_component);
  }
  for (std::size_t i = 0; i < faces.size(); ++i) {
    const Index f = faces[i], o = m.owner(f), n = fv->nbr(f);
    const double w = fv->weight(f);
    double hf = (w * face_h[uz(o)] + (1.0 - w) * face_h[uz(n)]).dot(m.face_area(f));
    if (skewed) {
      const Vec3 &sk = skew[i];
      const Vec3 &sf = m.face_area(f);
      for (int d = 0; d < 3; ++d) {
        if (solve_component[uz(d)])
          hf +=
              sf[d] *
              (w * gh[uz(o)].row(d).transpose() + (1.0 - w) * gh[uz(n)].row(d).transpose()).dot(sk);
      }
    }
    predict(f, w * face_r[uz(o)] + (1.0 - w) * face_r[uz(n)], hf);
  }
  const Index nif = m.n_internal_faces();
  for (Index f = nif; f < m.n_faces(); ++f) {
    if (fv->nbr(f) >= 0 || face_kind[uz(f - nif)] == detail::FaceFluxKind::none)
      continue;
    const Index o = m.owner(f);
    predict(f, face_r[uz(o)], face_h[uz(o)].dot(m.face_area(f)));
  }
  if (simplec)
    simplec_face_shift();
}

void IncompressibleSolver::Impl::simplec_face_shift() {
  const auto &m = fv->mesh();
  const Index nif = m.n_internal_faces();
  const auto faces = fv->coupled_faces();
  // ∇p° of the non-orthogonal part; the momentum predictor's ∇p of the same p when the schemes
  // agree (the default), so that it is not computed twice.
  std::vector<Vec3> g_own;
  if (!orthogonal && laplacian.gradient != gradient)
    g_own = fv::gradient(p, laplacian.gradient);
  const std::vector<Vec3> &g = g_own.empty() ? grad_p : g_own;
  for (std::size_t i = 0; i < faces.size(); ++i) {
    const Index f = faces[i], o = m.owner(f), n = fv->nbr(f);
    const double w = fv->weight(f);
    const double rt = w * rau[uz(o)] + (1.0 - w) * rau[uz(n)];
    double gs = m.face_area_magnitude(f) * fv->delta_coeff(f) * (p[n] - p[o]);
    if (!orthogonal)
      gs += (w * g[uz(o)] + (1.0 - w) * g[uz(n)]).dot(fv->correction(f));
    flux[uz(f)] += (rt - rau_face[uz(f)]) * gs;
    rau_face[uz(f)] = rt;
  }
  for (Index f = nif; f < m.n_faces(); ++f) {
    // Pressure faces, and inlet faces whose ∂p/∂n then follows the SIMPLEC correction.
    if (fv->nbr(f) >= 0 || face_kind[uz(f - nif)] == detail::FaceFluxKind::none)
      continue;
    const Index o = m.owner(f);
    const auto &c = p.coeffs(f);
    double gs = m.face_area_magnitude(f) * (c.gi * p[o] + c.gb);
    if (!orthogonal)
      gs += c.fraction * g[uz(o)].dot(fv->correction(f));
    flux[uz(f)] += (rau[uz(o)] - rau_face[uz(f)]) * gs;
    rau_face[uz(f)] = rau[uz(o)];
  }
}

} // namespace vtank::flow
