#include "vtank/fv/fvc.hpp"

#include "vtank/core/error.hpp"

namespace vtank::fvc {
namespace {
std::size_t uz(Index i) { return static_cast<std::size_t>(i); }

/// Per-volume values −(A ψ − b)/V of an operator's matrix, i.e. the explicit evaluation.
template <class T> std::vector<T> evaluate(const fv::FvMatrix<T> &a) {
  auto r = a.residual(); // b − A ψ
  const auto &m = a.fv_mesh().mesh();
  for (Index c = 0; c < m.n_cells(); ++c)
    r[uz(c)] = T(-r[uz(c)] / m.cell_volume(c));
  return r;
}
} // namespace

template <class T> std::vector<T> interpolate(const VolField<T> &psi) {
  const auto &fv = psi.fv_mesh();
  const auto &m = fv.mesh();
  std::vector<T> out(uz(m.n_faces()));
  for (Index f = 0; f < m.n_faces(); ++f) {
    const Index n = fv.nbr(f);
    if (n >= 0) {
      const double w = fv.weight(f);
      out[uz(f)] = T(w * psi[m.owner(f)] + (1.0 - w) * psi[n]);
    } else {
      out[uz(f)] = psi.boundary_value(f);
    }
  }
  return out;
}

fv::FaceScalars flux(const VolField<Vec3> &u) {
  const auto uf = interpolate(u);
  const auto &m = u.fv_mesh().mesh();
  fv::FaceScalars out(uz(m.n_faces()));
  for (Index f = 0; f < m.n_faces(); ++f)
    out[uz(f)] = uf[uz(f)].dot(m.face_area(f));
  return out;
}

fv::FaceScalars flux(const fv::FvMesh &fv, const std::function<Vec3(const Vec3 &)> &u) {
  const auto &m = fv.mesh();
  fv::FaceScalars out(uz(m.n_faces()));
  for (Index f = 0; f < m.n_faces(); ++f)
    out[uz(f)] = u(m.face_centre(f)).dot(m.face_area(f));
  return out;
}

std::vector<double> div(const fv::FvMesh &fv, const fv::FaceScalars &flux) {
  const auto &m = fv.mesh();
  std::vector<double> out(uz(m.n_total_cells()), 0.0);
  for (Index f = 0; f < m.n_faces(); ++f) {
    out[uz(m.owner(f))] += flux[uz(f)];
    const Index n = m.is_internal(f) ? m.neighbour(f) : -1;
    if (n >= 0)
      out[uz(n)] -= flux[uz(f)];
  }
  for (Index c = 0; c < m.n_cells(); ++c)
    out[uz(c)] /= m.cell_volume(c);
  return out;
}

template <class T>
std::vector<T> div(const fv::FaceScalars &flux, const VolField<T> &psi,
                   const fv::ConvectionScheme &scheme, const fv::GradientScheme &gradient) {
  auto &p = const_cast<VolField<T> &>(psi); // the matrix only reads ψ here
  return evaluate(fvm::div(flux, p, scheme, gradient));
}

template <class T>
std::vector<T> laplacian(double gamma, const VolField<T> &psi, const fv::LaplacianScheme &scheme) {
  auto &p = const_cast<VolField<T> &>(psi);
  return evaluate(fvm::laplacian(gamma, p, scheme));
}

double domain_integral(const fv::FvMesh &fv, std::span<const double> v) {
  const auto &m = fv.mesh();
  double s = 0.0;
  for (Index c = 0; c < m.n_cells(); ++c)
    s += v[uz(c)] * m.cell_volume(c);
  return fv.global_sum(s);
}

template std::vector<double> interpolate(const VolField<double> &);
template std::vector<Vec3> interpolate(const VolField<Vec3> &);
template std::vector<double> div(const fv::FaceScalars &, const VolField<double> &,
                                 const fv::ConvectionScheme &, const fv::GradientScheme &);
template std::vector<Vec3> div(const fv::FaceScalars &, const VolField<Vec3> &,
                               const fv::ConvectionScheme &, const fv::GradientScheme &);
template std::vector<double> laplacian(double, const VolField<double> &,
                                       const fv::LaplacianScheme &);
template std::vector<Vec3> laplacian(double, const VolField<Vec3> &, const fv::LaplacianScheme &);

} // namespace vtank::fvc
