#include "vtank/core/error.hpp"
#include "vtank/fv/fvm.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <type_traits>

namespace vtank::fv {

LaplacianScheme LaplacianScheme::parse(std::string_view spec, std::string_view gradient_spec) {
  LaplacianScheme s;
  s.gradient = GradientScheme::parse(gradient_spec);
  std::istringstream in{std::string(spec)};
  std::string name, rest;
  in >> name;
  if (name == "corrected")
    s.correction = Correction::corrected;
  else if (name == "uncorrected")
    s.correction = Correction::uncorrected;
  else if (name == "limited" && (in >> s.limit) && s.limit >= 0.0 && s.limit <= 1.0) {
    s.correction = Correction::limited;
  } else {
    throw InputError("unknown laplacian scheme '" + std::string(spec) +
                     "' (valid: corrected, uncorrected, limited <psi in [0, 1]>)");
  }
  if (in >> rest)
    throw InputError("laplacian scheme '" + std::string(spec) + "': extra words");
  return s;
}

} // namespace vtank::fv

namespace vtank::fvm {
namespace {

std::size_t uz(Index i) { return static_cast<std::size_t>(i); }
double magnitude(double v) { return std::abs(v); }
double magnitude(const Vec3 &v) { return v.norm(); }

/// Adds the laplacian's coefficients and sources to `a` (face by face, no temporary matrix).
/// Γ_f = gamma(f) (a functor, inlined); `g`: ∇ψ by scheme.gradient (n_total_cells entries) when the
/// scheme is corrected.
template <class T, class Gamma>
void laplacian_impl(FvMatrix<T> &a, const Gamma &gamma, VolField<T> &psi,
                    const fv::LaplacianScheme &scheme, const std::vector<fv::Gradient<T>> &g) {
  const auto &fv = psi.fv_mesh();
  const auto &m = fv.mesh();
  const bool correct = scheme.correction != fv::LaplacianScheme::Correction::uncorrected;
  if (correct && g.size() < uz(m.n_total_cells()))
    throw RunError("fvm::laplacian: the corrected scheme needs the gradient of all cells");
  const bool limited =
      scheme.correction == fv::LaplacianScheme::Correction::limited && scheme.limit < 1.0;
  const double lambda = limited ? scheme.limit / (1.0 - scheme.limit) : 1e300;
  const auto faces = fv.coupled_faces();
  const auto &x = psi.values();
  for (std::size_t i = 0; i < faces.size(); ++i) {
    const Index f = faces[i], o = m.owner(f), n = fv.nbr(f);
    const double gf = gamma(f);
    const double coef = gf * m.face_area_magnitude(f) * fv.delta_coeff(f);
    a.add_off_diag(i, coef, coef);
    a.diag[uz(o)] -= coef;
    const bool n_owned = n < m.n_cells();
    if (n_owned)
      a.diag[uz(n)] -= coef;
    if (!correct)
      continue;
    const double w = fv.weight(f);
    T corr = fv::FieldTraits<T>::zero();
    if constexpr (std::is_same_v<T, Vec3>) {
      // Row by row, the components the matrix assembles (FvMatrix::assembled_components).
      const Vec3 &k = fv.correction(f);
      for (int c = 0; c < 3; ++c) {
        if (a.assembled_components[uz(c)])
          corr[c] = gf * (w * g[uz(o)].row(c) + (1.0 - w) * g[uz(n)].row(c)).dot(k.transpose());
      }
    } else {
      const fv::Gradient<T> gface = w * g[uz(o)] + (1.0 - w) * g[uz(n)];
      corr = gf * fv::dot_grad(gface, fv.correction(f));
    }
    if (limited) {
      const double orth = magnitude(T(coef * (x[uz(n)] - x[uz(o)])));
      const double cm = magnitude(corr);
      if (cm > lambda * orth)
        corr = T(corr * (lambda * orth / cm));
    }
    a.source[uz(o)] -= corr;
    if (n_owned)
      a.source[uz(n)] += corr;
  }
  for (Index p = 0; p < static_cast<Index>(m.patches().size()); ++p) {
    if (fv.is_coupled_patch(p) || fv.is_empty_patch(p))
      continue;
    const auto &patch = m.patches()[uz(p)];
    for (Index f = patch.start; f < patch.end(); ++f) {
      const Index o = m.owner(f);
      const auto &c = psi.coeffs(f);
      const double gs = gamma(f) * m.face_area_magnitude(f);
      a.add_boundary_diag(f, gs * c.gi);
      a.source[uz(o)] -= gs * c.gb;
      if (correct && c.fraction > 0.0) {
        a.source[uz(o)] -= gamma(f) * c.fraction * fv::dot_grad(g[uz(o)], fv.correction(f));
      }
    }
  }
}

/// ∇ψ for the corrected schemes (empty for "uncorrected").
template <class T>
std::vector<fv::Gradient<T>> correction_gradient(const VolField<T> &psi,
                                                 const fv::LaplacianScheme &scheme) {
  if (scheme.correction == fv::LaplacianScheme::Correction::uncorrected)
    return {};
  return fv::gradient(psi, scheme.gradient);
}

} // namespace

template <class T>
FvMatrix<T> laplacian(double gamma, VolField<T> &psi, const fv::LaplacianScheme &scheme) {
  FvMatrix<T> a(psi);
  laplacian_impl(
      a, [gamma](Index) { return gamma; }, psi, scheme, correction_gradient(psi, scheme));
  return a;
}

template <class T>
void add_laplacian(FvMatrix<T> &a, double gamma, const fv::LaplacianScheme &scheme) {
  laplacian_impl(
      a, [gamma](Index) { return gamma; }, a.psi(), scheme, correction_gradient(a.psi(), scheme));
}

template <class T>
void add_laplacian(FvMatrix<T> &a, double gamma, const fv::LaplacianScheme &scheme,
                   const std::vector<fv::Gradient<T>> &grad) {
  laplacian_impl(
      a, [gamma](Index) { return gamma; }, a.psi(), scheme, grad);
}

template <class T>
FvMatrix<T> laplacian(const std::vector<double> &gamma_faces, VolField<T> &psi,
                      const fv::LaplacianScheme &scheme) {
  if (gamma_faces.size() != static_cast<std::size_t>(psi.fv_mesh().mesh().n_faces())) {
    throw RunError("fvm::laplacian: face diffusivity has the wrong size");
  }
  FvMatrix<T> a(psi);
  laplacian_impl(
      a, [&gamma_faces](Index f) { return gamma_faces[uz(f)]; }, psi, scheme,
      correction_gradient(psi, scheme));
  return a;
}

template FvMatrix<double> laplacian(double, VolField<double> &, const fv::LaplacianScheme &);
template FvMatrix<Vec3> laplacian(double, VolField<Vec3> &, const fv::LaplacianScheme &);
template void add_laplacian(FvMatrix<double> &, double, const fv::LaplacianScheme &);
template void add_laplacian(FvMatrix<Vec3> &, double, const fv::LaplacianScheme &);
template void add_laplacian(FvMatrix<double> &, double, const fv::LaplacianScheme &,
                            const std::vector<fv::Gradient<double>> &);
template void add_laplacian(FvMatrix<Vec3> &, double, const fv::LaplacianScheme &,
                            const std::vector<fv::Gradient<Vec3>> &);
template FvMatrix<double> laplacian(const std::vector<double> &, VolField<double> &,
                                    const fv::LaplacianScheme &);
template FvMatrix<Vec3> laplacian(const std::vector<double> &, VolField<Vec3> &,
                                  const fv::LaplacianScheme &);

} // namespace vtank::fvm
