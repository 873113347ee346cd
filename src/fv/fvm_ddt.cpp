#include "vtank/core/error.hpp"
#include "vtank/fv/fvm.hpp"

namespace vtank::fvm {
namespace {
std::size_t uz(Index i) { return static_cast<std::size_t>(i); }
} // namespace

template <class T> FvMatrix<T> ddt(double rho, const fv::TimeState &time, VolField<T> &psi) {
  const auto &m = psi.fv_mesh().mesh();
  FvMatrix<T> a(psi);
  if (time.scheme() == "steady")
    return a;
  const auto &v = m.cell_volumes();
  const auto &vo = time.is_moving() ? time.volumes_old() : v;
  const auto &voo = time.is_moving() ? time.volumes_old_old() : v;
  if (time.is_moving() && vo.size() < uz(m.n_cells())) {
    throw RunError("fvm::ddt: old cell volumes do not match the mesh");
  }
  if (psi.n_old_levels() == 0) {
    throw RunError("fvm::ddt(" + psi.name() + "): no old time level stored (store_old_time)");
  }
  const auto &x0 = psi.old_time(1);
  if (time.scheme() == "crank_nicolson" && time.step() >= 2) {
    if (time.is_moving())
      throw RunError("fvm::ddt: Crank-Nicolson is for static meshes only");
    auto &d0 = psi.ddt0();
    // d0 ← the derivative that ended the previous step, D^{n−1} = 2(ψ^{n−1} − ψ^{n−2})/Δt − D^{n−2}
    // (the first step was Euler, D^1 = (ψ^1 − ψ^0)/Δt).
    if (psi.ddt0_step() != time.step()) {
      const auto &x00 = psi.old_time(2);
      const double f = time.step() == 2 ? 1.0 : 2.0;
      for (std::size_t c = 0; c < d0.size(); ++c) {
        d0[c] = T(f * (x0[c] - x00[c]) / time.dt_old() - (time.step() == 2 ? 0.0 : 1.0) * d0[c]);
      }
      psi.set_ddt0_step(time.step());
    }
    const double r = 2.0 / time.dt();
    for (Index c = 0; c < m.n_cells(); ++c) {
      a.diag[uz(c)] += rho * r * v[uz(c)];
      a.source[uz(c)] += rho * v[uz(c)] * T(r * x0[uz(c)] + d0[uz(c)]);
    }
    return a;
  }
  const auto k = time.coefficients();
  if (k.c2 != 0.0 && psi.n_old_levels() < 2) {
    throw RunError("fvm::ddt(" + psi.name() + "): BDF2 needs two old time levels");
  }
  const auto &x00 = psi.old_time(2);
  for (Index c = 0; c < m.n_cells(); ++c) {
    const auto i = uz(c);
    a.diag[i] += rho * k.c0 * v[i];
    a.source[i] -= rho * T(k.c1 * vo[i] * x0[i] + k.c2 * voo[i] * x00[i]);
  }
  return a;
}

template <class T> FvMatrix<T> Sp(const std::vector<double> &coeff, VolField<T> &psi) {
  const auto &m = psi.fv_mesh().mesh();
  FvMatrix<T> a(psi);
  for (Index c = 0; c < m.n_cells(); ++c)
    a.diag[uz(c)] += coeff[uz(c)] * m.cell_volume(c);
  return a;
}

template <class T> FvMatrix<T> Su(const std::vector<T> &s, VolField<T> &psi) {
  const auto &m = psi.fv_mesh().mesh();
  FvMatrix<T> a(psi);
  for (Index c = 0; c < m.n_cells(); ++c)
    a.source[uz(c)] -= s[uz(c)] * m.cell_volume(c);
  return a;
}

template FvMatrix<double> ddt(double, const fv::TimeState &, VolField<double> &);
template FvMatrix<Vec3> ddt(double, const fv::TimeState &, VolField<Vec3> &);
template FvMatrix<double> Sp(const std::vector<double> &, VolField<double> &);
template FvMatrix<Vec3> Sp(const std::vector<double> &, VolField<Vec3> &);
template FvMatrix<double> Su(const std::vector<double> &, VolField<double> &);
template FvMatrix<Vec3> Su(const std::vector<Vec3> &, VolField<Vec3> &);

} // namespace vtank::fvm
