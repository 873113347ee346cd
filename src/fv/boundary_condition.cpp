#include "vtank/fv/boundary_condition.hpp"

#include "vtank/fv/field_traits.hpp"

namespace vtank::fv {
namespace {

template <class T> T one() { return FieldTraits<T>::one(); }
template <class T> T zero() { return FieldTraits<T>::zero(); }

} // namespace

template <class T>
void FixedValue<T>::evaluate(const PatchContext &ctx, std::span<const T>,
                             std::span<FaceCoeffs<T>> out) const {
  const auto &m = ctx.fv.mesh();
  const Index start = m.patches()[static_cast<std::size_t>(ctx.patch)].start;
  for (std::size_t i = 0; i < out.size(); ++i) {
    const Index f = start + static_cast<Index>(i);
    const T v = value_(m.face_centre(f), ctx.time);
    const double d = ctx.fv.delta_coeff(f);
    out[i] = {zero<T>(), v, T(-d * one<T>()), T(d * v), 1.0};
  }
}

template <class T>
void FixedGradient<T>::evaluate(const PatchContext &ctx, std::span<const T>,
                                std::span<FaceCoeffs<T>> out) const {
  const auto &m = ctx.fv.mesh();
  const Index start = m.patches()[static_cast<std::size_t>(ctx.patch)].start;
  for (std::size_t i = 0; i < out.size(); ++i) {
    const Index f = start + static_cast<Index>(i);
    const T g = gradient_(m.face_centre(f), ctx.time);
    out[i] = {one<T>(), T(g / ctx.fv.delta_coeff(f)), zero<T>(), g, 0.0};
  }
}

template <class T>
void ZeroGradient<T>::evaluate(const PatchContext &, std::span<const T>,
                               std::span<FaceCoeffs<T>> out) const {
  for (auto &c : out)
    c = {one<T>(), zero<T>(), zero<T>(), zero<T>(), 0.0};
}

template <class T>
void Mixed<T>::evaluate(const PatchContext &ctx, std::span<const T>,
                        std::span<FaceCoeffs<T>> out) const {
  const auto &m = ctx.fv.mesh();
  const Index start = m.patches()[static_cast<std::size_t>(ctx.patch)].start;
  for (std::size_t i = 0; i < out.size(); ++i) {
    const Index f = start + static_cast<Index>(i);
    const Vec3 &x = m.face_centre(f);
    const T v = value_(x, ctx.time), g = gradient_(x, ctx.time);
    const double w = fraction_(x, ctx.time), d = ctx.fv.delta_coeff(f);
    out[i] = {T((1.0 - w) * one<T>()), T(w * v + (1.0 - w) * g / d), T(-w * d * one<T>()),
              T(w * d * v + (1.0 - w) * g), w};
  }
}

template <class T>
void InletOutlet<T>::evaluate(const PatchContext &ctx, std::span<const T>,
                              std::span<FaceCoeffs<T>> out) const {
  const auto &m = ctx.fv.mesh();
  const Index start = m.patches()[static_cast<std::size_t>(ctx.patch)].start;
  for (std::size_t i = 0; i < out.size(); ++i) {
    const Index f = start + static_cast<Index>(i);
    if ((*flux_)[static_cast<std::size_t>(f)] < 0.0) {
      const T v = value_(m.face_centre(f), ctx.time);
      const double d = ctx.fv.delta_coeff(f);
      out[i] = {zero<T>(), v, T(-d * one<T>()), T(d * v), 1.0};
    } else {
      out[i] = {one<T>(), zero<T>(), zero<T>(), zero<T>(), 0.0};
    }
  }
}

template <>
void Symmetry<double>::evaluate(const PatchContext &, std::span<const double>,
                                std::span<FaceCoeffs<double>> out) const {
  for (auto &c : out)
    c = {1.0, 0.0, 0.0, 0.0, 0.0};
}

template <>
void Symmetry<Vec3>::evaluate(const PatchContext &ctx, std::span<const Vec3> phi_p,
                              std::span<FaceCoeffs<Vec3>> out) const {
  const auto &m = ctx.fv.mesh();
  const Index start = m.patches()[static_cast<std::size_t>(ctx.patch)].start;
  for (std::size_t i = 0; i < out.size(); ++i) {
    const Index f = start + static_cast<Index>(i);
    const Vec3 n = ctx.fv.normal(f);
    const double d = ctx.fv.delta_coeff(f);
    const Vec3 nn = n.cwiseProduct(n);
    const Vec3 vi = Vec3::Ones() - nn;
    const Vec3 &u = phi_p[i];
    const Vec3 ub = u - n.dot(u) * n;
    // Implicit diagonal part vi ⊙ u, the rest explicit with the current owner value.
    out[i] = {vi, Vec3(ub - vi.cwiseProduct(u)), Vec3(-d * nn),
              Vec3((ub - u) * d + d * nn.cwiseProduct(u)), 0.0};
  }
}

const std::vector<std::string> &condition_types() {
  static const std::vector<std::string> names{
      "fixed_value", "zero_gradient", "fixed_gradient", "mixed", "inlet_outlet",
      "symmetry",    "slip",          "moving_wall",    "empty", "processor"};
  return names;
}

std::unique_ptr<BoundaryCondition<Vec3>> moving_wall(std::function<Vec3(double)> centre,
                                                     std::function<Vec3(double)> velocity,
                                                     std::function<Vec3(double)> omega) {
  auto v = PatchValue<Vec3>(PatchValue<Vec3>::Function(
      [c = std::move(centre), vc = std::move(velocity), w = std::move(omega)](
          const Vec3 &x, double t) { return Vec3(vc(t) + w(t).cross(x - c(t))); }));
  return std::make_unique<FixedValue<Vec3>>(std::move(v), "moving_wall");
}

template class FixedValue<double>;
template class FixedValue<Vec3>;
template class FixedGradient<double>;
template class FixedGradient<Vec3>;
template class ZeroGradient<double>;
template class ZeroGradient<Vec3>;
template class Mixed<double>;
template class Mixed<Vec3>;
template class InletOutlet<double>;
template class InletOutlet<Vec3>;
template class Symmetry<double>;
template class Symmetry<Vec3>;

} // namespace vtank::fv
