// Anderson acceleration of the steady SIMPLE(C) iteration: the state x = (u, p, F) of the
// owned cells and the faces, packed into one vector (docs/flow-methods.md, "Accelerated SIMPLE").
#include "vtank/flow/solver_impl.hpp"

#include <algorithm>
#include <cmath>

namespace vtank::flow {
namespace {
std::size_t uz(Index i) { return static_cast<std::size_t>(i); }

/// The history is dropped whenever ‖f‖ grows from one SIMPLE iteration to the next: on the
/// cavity (Re 100 / 400 / 1000, depth 2) and pitzDaily 2-D this never takes more iterations than
/// plain SIMPLEC, without it depth 3 took 287 iterations on pitzDaily against 227 plain
/// (docs/flow-performance.md, "sixth round").
constexpr double anderson_restart_growth = 1.0;
} // namespace

template <class F> void IncompressibleSolver::Impl::for_each_state_face_range(F &&range) const {
  const auto &m = fv->mesh();
  range(Index{0}, m.n_internal_faces(), 1.0);
  for (Index pi = 0; pi < static_cast<Index>(m.patches().size()); ++pi) {
    if (fv->is_empty_patch(pi))
      continue; // F = 0 there in every iterate: not part of the state
    const auto &patch = m.patches()[uz(pi)];
    range(patch.start, patch.end(), fv->is_coupled_patch(pi) ? 0.5 : 1.0);
  }
}

void IncompressibleSolver::Impl::pack_state(std::vector<double> &out) const {
  const auto &m = fv->mesh();
  out.clear();
  for (Index c = 0; c < m.n_cells(); ++c) {
    for (int k = 0; k < 3; ++k) {
      if (solve_component[uz(k)])
        out.push_back(u[c][k]);
    }
  }
  for (Index c = 0; c < m.n_cells(); ++c)
    out.push_back(p[c]);
  for_each_state_face_range([&](Index begin, Index end, double) {
    out.insert(out.end(), flux.begin() + begin, flux.begin() + end);
  });
}

void IncompressibleSolver::Impl::unpack_state(const std::vector<double> &in) {
  const auto &m = fv->mesh();
  std::size_t j = 0;
  for (Index c = 0; c < m.n_cells(); ++c) {
    for (int k = 0; k < 3; ++k) {
      if (solve_component[uz(k)])
        u[c][k] = in[j++];
    }
  }
  for (Index c = 0; c < m.n_cells(); ++c)
    p[c] = in[j++];
  for_each_state_face_range([&](Index begin, Index end, double) {
    for (Index f = begin; f < end; ++f)
      flux[uz(f)] = in[j++];
  });
  u.correct_boundary_conditions(u.time());
  p.correct_boundary_conditions(p.time());
}

void IncompressibleSolver::Impl::set_state_weights() {
  const auto &m = fv->mesh();
  double volume = 0.0, u_max = 0.0;
  for (Index c = 0; c < m.n_cells(); ++c) {
    volume += m.cell_volume(c);
    u_max = std::max(u_max, u[c].norm());
  }
  volume = fv->global_sum(volume);
  u_max = m.halo().comm().max(u_max);
  const double u_scale = u_max > 0.0 ? u_max : 1.0;
  state_w.clear();
  for (Index c = 0; c < m.n_cells(); ++c) {
    for (int k = 0; k < 3; ++k) {
      if (solve_component[uz(k)])
        state_w.push_back(m.cell_volume(c) / volume);
    }
  }
  for (Index c = 0; c < m.n_cells(); ++c)
    state_w.push_back(m.cell_volume(c) / (u_scale * u_scale * volume));
  for_each_state_face_range([&](Index begin, Index end, double share) {
    for (Index f = begin; f < end; ++f)
      state_w.push_back(share / (fv->delta_coeff(f) * m.face_area_magnitude(f) * volume));
  });
}

void IncompressibleSolver::Impl::accelerate() {
  if (!anderson) {
    anderson = std::make_unique<linalg::AndersonAcceleration>(
        settings.anderson_depth, settings.anderson_damping, anderson_restart_growth,
        fv->mesh().halo().comm());
    set_state_weights();
  }
  pack_state(state_g);
  anderson->mix(state_x, state_g, state_w);
  unpack_state(state_x);
}

} // namespace vtank::flow
