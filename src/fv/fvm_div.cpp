#include "vtank/core/error.hpp"
#include "vtank/fv/fvm.hpp"

#include <algorithm>

namespace vtank::fvm {
namespace {

std::size_t uz(Index i) { return static_cast<std::size_t>(i); }

double component(double v, int) { return v; }
double component(const Vec3 &v, int k) { return v[k]; }
double grad_dot(const Vec3 &g, int, const Vec3 &d) { return g.dot(d); }
double grad_dot(const Mat3 &g, int k, const Vec3 &d) { return g.row(k).dot(d); }

template <class T>
void div_impl(FvMatrix<T> &a, const fv::FaceScalars &flux, const fv::ConvectionScheme &scheme,
              const std::vector<fv::Gradient<T>> &g) {
  const VolField<T> &psi = a.psi();
  const auto &fv = psi.fv_mesh();
  const auto &m = fv.mesh();
  if (flux.size() != uz(m.n_faces()))
    throw RunError("fvm::div: face flux has the wrong size");
  if (scheme.needs_gradient() && g.size() < uz(m.n_total_cells()))
    throw RunError("fvm::div: the scheme needs the gradient of all cells");
  const bool use_g = scheme.needs_gradient();
  const unsigned terms = scheme.stencil_terms();
  const auto faces = fv.coupled_faces();
  const auto &x = psi.values();
  constexpr int nc = fv::FieldTraits<T>::n_components;
  for (std::size_t i = 0; i < faces.size(); ++i) {
    const Index f = faces[i], o = m.owner(f), n = fv.nbr(f);
    const double F = flux[uz(f)];
    const bool n_owned = n < m.n_cells();
    a.diag[uz(o)] += std::max(F, 0.0);
    a.add_off_diag(i, std::min(F, 0.0), n_owned ? -std::max(F, 0.0) : 0.0);
    if (n_owned)
      a.diag[uz(n)] -= std::min(F, 0.0);
    const bool from_owner = F >= 0.0;
    const Index c = from_owner ? o : n, d = from_owner ? n : o;
    const Vec3 &xf = m.face_centre(f);
    const Vec3 dcd = m.cell_centre(d) - m.cell_centre(c);
    const Vec3 dcf = xf - m.cell_centre(c), ddf = xf - m.cell_centre(d);
    fv::FaceStencil stencils[nc];
    int assembled[nc];
    std::size_t n_assembled = 0;
    for (int k = 0; k < nc; ++k) {
      if (nc > 1 && !a.assembled_components[uz(k)])
        continue; // no correction for it (e.g. the out-of-plane velocity of a 2-D mesh)
      assembled[n_assembled] = k;
      fv::FaceStencil &s = stencils[n_assembled++];
      s.phi_c = component(x[uz(c)], k);
      s.phi_d = component(x[uz(d)], k);
      s.w_c = from_owner ? fv.weight(f) : 1.0 - fv.weight(f);
      if (use_g) {
        // Only the entries the scheme reads (linear upwind: ∇φ_C·(x_f − x_C) alone).
        if ((terms & fv::FaceStencil::grad_cd) != 0U)
          s.grad_c_cd = grad_dot(g[uz(c)], k, dcd);
        if ((terms & fv::FaceStencil::grad_cf) != 0U)
          s.grad_c_f = grad_dot(g[uz(c)], k, dcf);
        if ((terms & fv::FaceStencil::grad_df) != 0U)
          s.grad_d_f = grad_dot(g[uz(d)], k, ddf);
      }
    }
    double phi_f_minus_phi_c[nc];
    scheme.corrections(std::span<const fv::FaceStencil>(stencils, n_assembled),
                       std::span<double>(phi_f_minus_phi_c, n_assembled));
    T corr = fv::FieldTraits<T>::zero(); // (T{} leaves an Eigen vector uninitialised)
    for (std::size_t j = 0; j < n_assembled; ++j)
      fv::FieldTraits<T>::set_component(corr, assembled[j], F * phi_f_minus_phi_c[j]);
    a.source[uz(o)] -= corr;
    if (n_owned)
      a.source[uz(n)] += corr;
  }
  for (Index p = 0; p < static_cast<Index>(m.patches().size()); ++p) {
    if (fv.is_coupled_patch(p) || fv.is_empty_patch(p))
      continue;
    const auto &patch = m.patches()[uz(p)];
    for (Index f = patch.start; f < patch.end(); ++f) {
      const auto &cf = psi.coeffs(f);
      const double F = flux[uz(f)];
      a.add_boundary_diag(f, F * cf.vi);
      a.source[uz(m.owner(f))] -= F * cf.vb;
    }
  }
}

} // namespace

template <class T>
FvMatrix<T> div(const fv::FaceScalars &flux, VolField<T> &psi, const fv::ConvectionScheme &scheme,
                const fv::GradientScheme &gradient) {
  FvMatrix<T> a(psi);
  std::vector<fv::Gradient<T>> g;
  if (scheme.needs_gradient())
    g = fv::gradient(psi, gradient);
  div_impl(a, flux, scheme, g);
  return a;
}

template <class T>
void add_div(FvMatrix<T> &a, const fv::FaceScalars &flux, const fv::ConvectionScheme &scheme,
             const std::vector<fv::Gradient<T>> &grad) {
  div_impl(a, flux, scheme, grad);
}

template FvMatrix<double> div(const fv::FaceScalars &, VolField<double> &,
                              const fv::ConvectionScheme &, const fv::GradientScheme &);
template FvMatrix<Vec3> div(const fv::FaceScalars &, VolField<Vec3> &, const fv::ConvectionScheme &,
                            const fv::GradientScheme &);
template void add_div(FvMatrix<double> &, const fv::FaceScalars &, const fv::ConvectionScheme &,
                      const std::vector<fv::Gradient<double>> &);
template void add_div(FvMatrix<Vec3> &, const fv::FaceScalars &, const fv::ConvectionScheme &,
                      const std::vector<fv::Gradient<Vec3>> &);

} // namespace vtank::fvm
