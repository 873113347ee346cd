// SIMPLE(C) iterations and PISO/PIMPLE time steps; residuals, continuity and Courant numbers.
#include "vtank/core/error.hpp"
#include "vtank/flow/solver_impl.hpp"

#include <algorithm>
#include <cmath>

namespace vtank::flow {
namespace {
std::size_t uz(Index i) { return static_cast<std::size_t>(i); }
} // namespace

double IncompressibleSolver::Impl::continuity_error() {
  const auto &m = fv->mesh();
  auto &d = b_work;
  std::fill(d.begin(), d.end(), 0.0);
  for (Index f = 0; f < m.n_faces(); ++f) {
    d[uz(m.owner(f))] += flux[uz(f)];
    const Index n = fv->nbr(f);
    if (n >= 0 && n < m.n_cells())
      d[uz(n)] -= flux[uz(f)];
  }
  double s = 0.0, v = 0.0;
  for (Index c = 0; c < m.n_cells(); ++c) {
    s += std::abs(d[uz(c)]);
    v += m.cell_volume(c);
  }
  return fv->global_sum(s) / fv->global_sum(v);
}

double IncompressibleSolver::Impl::courant_number() {
  const auto &m = fv->mesh();
  auto &a = b_work;
  std::fill(a.begin(), a.end(), 0.0);
  for (Index f = 0; f < m.n_faces(); ++f) {
    a[uz(m.owner(f))] += std::abs(flux[uz(f)]);
    const Index n = fv->nbr(f);
    if (n >= 0 && n < m.n_cells())
      a[uz(n)] += std::abs(flux[uz(f)]);
  }
  double co = 0.0;
  for (Index c = 0; c < m.n_cells(); ++c)
    co = std::max(co, 0.5 * a[uz(c)] * time.dt() / m.cell_volume(c));
  return m.halo().comm().max(co);
}

StepReport IncompressibleSolver::Impl::simple_iteration() {
  ++iteration;
  update_face_kinds();
  p.correct_boundary_conditions(p.time());
  u.correct_boundary_conditions(u.time());
  StepReport r;
  r.time = static_cast<double>(iteration);
  r.dt = 1.0;
  r.outer_iterations = 1;
  const bool accelerated = settings.anderson_depth > 0 && iteration >= settings.anderson_start;
  if (accelerated)
    pack_state(state_x);
  const auto [ru, iu] = momentum(settings.relax_u, true);
  const bool simplec = settings.algorithm == Algorithm::simplec;
  const auto [rp, ip] = pressure_corrector(settings.relax_p, simplec, !accelerated);
  r.residual_u = ru;
  r.residual_p = rp;
  r.linear_iterations_u = iu;
  r.linear_iterations_p = ip;
  r.continuity = continuity_error();
  if (accelerated)
    accelerate();
  return r;
}

StepReport IncompressibleSolver::Impl::transient_step() {
  time.advance();
  const double t = time.time();
  u.store_old_time();
  flux_old_old = flux_old;
  flux_old = flux;
  StepReport r;
  r.time = t;
  r.dt = time.dt();
  const int n_outer = settings.n_outer;
  for (int outer = 0; outer < n_outer; ++outer) {
    update_face_kinds();
    u.correct_boundary_conditions(t);
    p.correct_boundary_conditions(t);
    bool final = outer == n_outer - 1;
    const double alpha = final ? 1.0 : settings.relax_u;
    const auto [ru, iu] = momentum(alpha, true);
    r.linear_iterations_u += iu;
    double first_p = -1.0;
    for (int corr = 0; corr < settings.n_correctors; ++corr) {
      const double ap = final ? 1.0 : settings.relax_p;
      const auto [rp, ip] = pressure_corrector(ap, false);
      if (first_p < 0.0)
        first_p = rp;
      r.linear_iterations_p += ip;
    }
    if (outer == 0) {
      r.residual_u = ru;
      r.residual_p = first_p;
    }
    ++r.outer_iterations;
    if (final)
      break;
    // PIMPLE residual control: converged outer iterations end with one final iteration.
    if (outer > 0 && ru < settings.outer_tolerance && first_p < settings.outer_tolerance)
      outer = n_outer - 2;
  }
  r.continuity = continuity_error();
  r.max_courant = courant_number();
  if (settings.max_courant > 0.0) {
    // Δt for the next step (after OpenFOAM's setDeltaT): growth ≤ 1.2×, at most max_dt.
    const double f = settings.max_courant / (r.max_courant + 1e-300);
    const double g = std::min(std::min(f, 1.0 + 0.1 * f), 1.2);
    time.set_dt(std::min(g * time.dt(), settings.max_dt));
  }
  return r;
}

} // namespace vtank::flow
