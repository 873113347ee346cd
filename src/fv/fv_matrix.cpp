#include "vtank/fv/fv_matrix.hpp"

#include "vtank/core/error.hpp"

#include <algorithm>

namespace vtank::fv {
namespace {
std::size_t uz(Index i) { return static_cast<std::size_t>(i); }
} // namespace

template <class T>
FvMatrix<T>::FvMatrix(VolField<T> &psi)
    : diag(uz(psi.fv_mesh().n_cells()), 0.0), upper(psi.fv_mesh().coupled_faces().size(), 0.0),
      lower(upper.size(), 0.0), boundary_diag(diag.size(), FieldTraits<T>::zero()),
      source(diag.size(), FieldTraits<T>::zero()), psi_(&psi) {}

template <class T> void FvMatrix<T>::set_zero() {
  std::fill(diag.begin(), diag.end(), 0.0);
  std::fill(upper.begin(), upper.end(), 0.0);
  std::fill(lower.begin(), lower.end(), 0.0);
  std::fill(boundary_diag.begin(), boundary_diag.end(), FieldTraits<T>::zero());
  std::fill(source.begin(), source.end(), FieldTraits<T>::zero());
}

template <class T> FvMatrix<T> &FvMatrix<T>::operator+=(const FvMatrix &o) {
  if (o.psi_ != psi_)
    throw RunError("FvMatrix: adding equations of different fields");
  for (std::size_t i = 0; i < diag.size(); ++i) {
    diag[i] += o.diag[i];
    boundary_diag[i] += o.boundary_diag[i];
    source[i] += o.source[i];
  }
  for (std::size_t i = 0; i < upper.size(); ++i) {
    upper[i] += o.upper[i];
    lower[i] += o.lower[i];
  }
  return *this;
}

template <class T> FvMatrix<T> &FvMatrix<T>::operator*=(double s) {
  for (std::size_t i = 0; i < diag.size(); ++i) {
    diag[i] *= s;
    boundary_diag[i] *= s;
    source[i] *= s;
  }
  for (std::size_t i = 0; i < upper.size(); ++i) {
    upper[i] *= s;
    lower[i] *= s;
  }
  return *this;
}

template <class T> FvMatrix<T> &FvMatrix<T>::operator-=(const FvMatrix &o) {
  // In place: no negated copy of o (one FvMatrix<Vec3> is ~100 B per cell).
  if (o.psi_ != psi_)
    throw RunError("FvMatrix: subtracting equations of different fields");
  for (std::size_t i = 0; i < diag.size(); ++i) {
    diag[i] -= o.diag[i];
    boundary_diag[i] -= o.boundary_diag[i];
    source[i] -= o.source[i];
  }
  for (std::size_t i = 0; i < upper.size(); ++i) {
    upper[i] -= o.upper[i];
    lower[i] -= o.lower[i];
  }
  return *this;
}

template <class T> FvMatrix<T> FvMatrix<T>::operator-() const {
  FvMatrix m = *this;
  m *= -1.0;
  return m;
}

template <class T> FvMatrix<T> &FvMatrix<T>::add_source(const std::vector<T> &s) {
  const auto &m = fv_mesh().mesh();
  if (s.size() < diag.size())
    throw RunError("FvMatrix: source field too short");
  for (Index c = 0; c < m.n_cells(); ++c)
    source[uz(c)] += s[uz(c)] * m.cell_volume(c);
  return *this;
}

template <class T> void FvMatrix<T>::relax(double alpha) {
  if (!(alpha > 0.0 && alpha <= 1.0)) {
    throw InputError("under-relaxation factor must be in (0, 1], got " + std::to_string(alpha));
  }
  for (std::size_t c = 0; c < diag.size(); ++c) {
    const double d = diag[c] / alpha;
    source[c] += (d - diag[c]) * psi_->values()[c];
    diag[c] = d;
  }
}

template <class T> std::vector<T> FvMatrix<T>::residual() const {
  const auto &fv = fv_mesh();
  const auto &m = fv.mesh();
  const auto &x = psi_->values();
  std::vector<T> r(diag.size());
  for (std::size_t c = 0; c < r.size(); ++c) {
    r[c] = T(source[c] - diag[c] * x[c] - FieldTraits<T>::cmul(boundary_diag[c], x[c]));
  }
  const auto faces = fv.coupled_faces();
  for (std::size_t i = 0; i < faces.size(); ++i) {
    const Index o = m.owner(faces[i]), n = fv.nbr(faces[i]);
    r[uz(o)] -= upper[i] * x[uz(n)];
    if (n < m.n_cells())
      r[uz(n)] -= lower[i] * x[uz(o)];
  }
  return r;
}

template <class T>
std::vector<linalg::SolveReport> FvMatrix<T>::solve(linalg::LinearSolver &solver) {
  const auto &fv = fv_mesh();
  const auto n = diag.size();
  double dsum = 0.0;
  for (double d : diag)
    dsum += d;
  const double sign = fv.global_sum(dsum) < 0.0 ? -1.0 : 1.0;
  linalg::CsrMatrix a(fv.pattern());
  std::vector<double> b(n), x(n);
  std::vector<linalg::SolveReport> reports;
  constexpr int nc = FieldTraits<T>::n_components;
  for (int k = 0; k < nc; ++k) {
    a.set_zero();
    for (std::size_t c = 0; c < n; ++c) {
      a.add_diag(static_cast<Index>(c),
                 sign * (diag[c] + FieldTraits<T>::component(boundary_diag[c], k)));
      b[c] = sign * FieldTraits<T>::component(source[c], k);
      x[c] = FieldTraits<T>::component(psi_->values()[c], k);
    }
    for (std::size_t i = 0; i < upper.size(); ++i) {
      a.add_face(static_cast<Index>(i), sign * upper[i], sign * lower[i]);
    }
    const std::string name = nc == 1 ? psi_->name() : psi_->name() + "xyz"[k];
    reports.push_back(solver.solve(a, b, x, name));
    for (std::size_t c = 0; c < n; ++c)
      FieldTraits<T>::set_component(psi_->values()[c], k, x[c]);
  }
  psi_->correct_boundary_conditions(psi_->time());
  return reports;
}

template class FvMatrix<double>;
template class FvMatrix<Vec3>;

} // namespace vtank::fv
