#include "vtank/fv/fv_matrix.hpp"

#include "vtank/core/error.hpp"

#include <algorithm>

namespace vtank::fv {
namespace {
std::size_t uz(Index i) { return static_cast<std::size_t>(i); }
} // namespace

template <class T>
FvMatrix<T>::FvMatrix(VolField<T> &psi)
    : diag(uz(psi.fv_mesh().n_cells()), 0.0), source(diag.size(), FieldTraits<T>::zero()),
      boundary_diag(psi.fv_mesh().boundary_cells().size(), FieldTraits<T>::zero()), psi_(&psi),
      n_faces_(psi.fv_mesh().coupled_faces().size()), upper_(n_faces_, 0.0), lower_(n_faces_, 0.0) {
}

template <class T>
FvMatrix<T>::FvMatrix(VolField<T> &psi, linalg::CsrMatrix &offdiag)
    : diag(uz(psi.fv_mesh().n_cells()), 0.0), source(diag.size(), FieldTraits<T>::zero()),
      boundary_diag(psi.fv_mesh().boundary_cells().size(), FieldTraits<T>::zero()), psi_(&psi),
      n_faces_(psi.fv_mesh().coupled_faces().size()), ext_(&offdiag), ext_pat_(&offdiag.pattern()) {
  if (ext_pat_ != psi.fv_mesh().pattern().get())
    throw RunError("FvMatrix: the off-diagonal matrix is not on the mesh's pattern");
  if (!psi.fv_mesh().one_entry_per_face())
    throw RunError("FvMatrix: two faces join the same cells; off-diagonals cannot be shared");
  ext_->set_zero();
  ext_vals_ = ext_->values();
}

template <class T>
FvMatrix<T>::FvMatrix(const FvMatrix &o)
    : diag(o.diag), source(o.source), boundary_diag(o.boundary_diag),
      assembled_components(o.assembled_components), psi_(o.psi_), n_faces_(o.n_faces_),
      upper_(o.upper_), lower_(o.lower_) {
  if (o.ext_ != nullptr) {
    upper_.resize(n_faces_);
    lower_.resize(n_faces_);
    for (std::size_t i = 0; i < n_faces_; ++i) {
      upper_[i] = o.upper(i);
      lower_[i] = o.lower(i);
    }
  }
}

template <class T> void FvMatrix<T>::set_zero() {
  std::fill(diag.begin(), diag.end(), 0.0);
  std::fill(upper_.begin(), upper_.end(), 0.0);
  std::fill(lower_.begin(), lower_.end(), 0.0);
  if (ext_ != nullptr) {
    ext_->set_zero();
    ext_vals_ = ext_->values();
  }
  std::fill(boundary_diag.begin(), boundary_diag.end(), FieldTraits<T>::zero());
  std::fill(source.begin(), source.end(), FieldTraits<T>::zero());
}

template <class T> FvMatrix<T> &FvMatrix<T>::operator+=(const FvMatrix &o) {
  if (o.psi_ != psi_)
    throw RunError("FvMatrix: adding equations of different fields");
  for (std::size_t i = 0; i < diag.size(); ++i) {
    diag[i] += o.diag[i];
    source[i] += o.source[i];
  }
  for (std::size_t i = 0; i < boundary_diag.size(); ++i)
    boundary_diag[i] += o.boundary_diag[i];
  for (std::size_t i = 0; i < n_faces_; ++i)
    add_off_diag(i, o.upper(i), o.lower(i));
  if (ext_ != nullptr)
    ext_->mark_modified();
  return *this;
}

template <class T> FvMatrix<T> &FvMatrix<T>::operator*=(double s) {
  for (std::size_t i = 0; i < diag.size(); ++i) {
    diag[i] *= s;
    source[i] *= s;
  }
  for (auto &v : boundary_diag)
    v *= s;
  if (ext_ == nullptr) {
    for (std::size_t i = 0; i < n_faces_; ++i) {
      upper_[i] *= s;
      lower_[i] *= s;
    }
  } else {
    for (std::size_t i = 0; i < n_faces_; ++i) {
      ext_vals_[static_cast<std::size_t>(ext_pat_->upper_pos(static_cast<Index>(i)))] *= s;
      const auto l = ext_pat_->lower_pos(static_cast<Index>(i));
      if (l >= 0)
        ext_vals_[static_cast<std::size_t>(l)] *= s;
    }
  }
  if (ext_ != nullptr)
    ext_->mark_modified();
  return *this;
}

template <class T> FvMatrix<T> &FvMatrix<T>::operator-=(const FvMatrix &o) {
  // In place: no negated copy of o (one FvMatrix<Vec3> is ~100 B per cell).
  if (o.psi_ != psi_)
    throw RunError("FvMatrix: subtracting equations of different fields");
  for (std::size_t i = 0; i < diag.size(); ++i) {
    diag[i] -= o.diag[i];
    source[i] -= o.source[i];
  }
  for (std::size_t i = 0; i < boundary_diag.size(); ++i)
    boundary_diag[i] -= o.boundary_diag[i];
  for (std::size_t i = 0; i < n_faces_; ++i)
    add_off_diag(i, -o.upper(i), -o.lower(i));
  if (ext_ != nullptr)
    ext_->mark_modified();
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
  const auto bc = fv.boundary_cells();
  std::size_t k = 0;
  for (std::size_t c = 0; c < r.size(); ++c) {
    T bd = FieldTraits<T>::zero();
    if (k < bc.size() && uz(bc[k]) == c)
      bd = boundary_diag[k++];
    r[c] = T(source[c] - diag[c] * x[c] - FieldTraits<T>::cmul(bd, x[c]));
  }
  const auto faces = fv.coupled_faces();
  for (std::size_t i = 0; i < faces.size(); ++i) {
    const Index o = m.owner(faces[i]), n = fv.nbr(faces[i]);
    r[uz(o)] -= upper(i) * x[uz(n)];
    if (n < m.n_cells())
      r[uz(n)] -= lower(i) * x[uz(o)];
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
  const auto bc = fv.boundary_cells();
  for (int k = 0; k < nc; ++k) {
    a.set_zero();
    std::size_t j = 0;
    for (std::size_t c = 0; c < n; ++c) {
      T bd = FieldTraits<T>::zero();
      if (j < bc.size() && uz(bc[j]) == c)
        bd = boundary_diag[j++];
      a.add_diag(static_cast<Index>(c), sign * (diag[c] + FieldTraits<T>::component(bd, k)));
      b[c] = sign * FieldTraits<T>::component(source[c], k);
      x[c] = FieldTraits<T>::component(psi_->values()[c], k);
    }
    for (std::size_t i = 0; i < n_faces_; ++i)
      a.add_face(static_cast<Index>(i), sign * upper(i), sign * lower(i));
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
