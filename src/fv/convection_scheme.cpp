#include "vtank/fv/convection_scheme.hpp"

#include "vtank/core/error.hpp"
#include "vtank/linalg/solver_options.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace vtank::fv {
namespace {

/// corrections() by the scheme's own correction(), called without virtual dispatch.
template <class Scheme> class SchemeWithCorrections : public ConvectionScheme {
public:
  void corrections(std::span<const FaceStencil> s, std::span<double> out) const final {
    const auto &scheme = static_cast<const Scheme &>(*this);
    for (std::size_t k = 0; k < s.size(); ++k)
      out[k] = scheme.Scheme::correction(s[k]);
  }
};

class Upwind final : public SchemeWithCorrections<Upwind> {
public:
  [[nodiscard]] std::string name() const override { return "upwind"; }
  [[nodiscard]] bool needs_gradient() const override { return false; }
  [[nodiscard]] double correction(const FaceStencil &) const override { return 0.0; }
};

/// Distance-weighted linear interpolation (second order on orthogonal, unskewed meshes).
class Linear final : public SchemeWithCorrections<Linear> {
public:
  [[nodiscard]] std::string name() const override { return "linear"; }
  [[nodiscard]] bool needs_gradient() const override { return false; }
  [[nodiscard]] double correction(const FaceStencil &s) const override {
    return (1.0 - s.w_c) * (s.phi_d - s.phi_c);
  }
};

/// Gradient-corrected central differencing, ½(φ_C + φ_D) + ½[∇φ_C·(x_f − x_C) + ∇φ_D·(x_f − x_D)]
/// (flow-solver spec; second order on skewed and distorted meshes), blended with upwind by γ.
class Blended final : public SchemeWithCorrections<Blended> {
public:
  Blended(double gamma, std::string name) : gamma_(gamma), name_(std::move(name)) {}
  [[nodiscard]] std::string name() const override { return name_; }
  [[nodiscard]] unsigned stencil_terms() const override {
    return FaceStencil::grad_cf | FaceStencil::grad_df;
  }
  [[nodiscard]] double correction(const FaceStencil &s) const override {
    const double cd = 0.5 * (s.phi_c + s.phi_d) + 0.5 * (s.grad_c_f + s.grad_d_f);
    return gamma_ * (cd - s.phi_c);
  }

private:
  double gamma_;
  std::string name_;
};

/// Second-order upwind: φ_f = φ_C + ∇φ_C·(x_f − x_C).
class LinearUpwind final : public SchemeWithCorrections<LinearUpwind> {
public:
  [[nodiscard]] std::string name() const override { return "linear_upwind"; }
  [[nodiscard]] unsigned stencil_terms() const override { return FaceStencil::grad_cf; }
  [[nodiscard]] double correction(const FaceStencil &s) const override { return s.grad_c_f; }
};

/// Limited: φ_f = φ_C + ψ(r) (1 − w_C)(φ_D − φ_C), i.e. ψ = 1 is linear, ψ = 0 upwind.
class Limited final : public SchemeWithCorrections<Limited> {
public:
  Limited(std::string name, FluxLimiter limiter)
      : name_(std::move(name)), limiter_(std::move(limiter)) {}
  [[nodiscard]] std::string name() const override { return name_; }
  [[nodiscard]] double correction(const FaceStencil &s) const override {
    const double jump = s.phi_d - s.phi_c;
    if (std::abs(jump) <= 1e-12 * (std::abs(s.phi_c) + std::abs(s.phi_d)) || jump == 0.0) {
      return 0.0;
    }
    const double r = 2.0 * s.grad_c_cd / jump - 1.0;
    return std::clamp(limiter_(r), 0.0, 2.0) * (1.0 - s.w_c) * jump;
  }

private:
  std::string name_;
  FluxLimiter limiter_;
};

double van_leer(double r) { return (r + std::abs(r)) / (1.0 + std::abs(r)); }
double minmod(double r) { return std::max(0.0, std::min(r, 1.0)); }
double superbee(double r) { return std::max({0.0, std::min(2.0 * r, 1.0), std::min(r, 2.0)}); }
double van_albada(double r) { return r > 0.0 ? r * (r + 1.0) / (r * r + 1.0) : 0.0; }
double mc(double r) { return std::max(0.0, std::min({2.0 * r, 0.5 * (1.0 + r), 2.0})); }

/// Jasak's Gamma NVD scheme as a limiter: φ̃_C = r/(r + 1) (normalised upwind value);
/// ψ = 0 outside (0, 1), φ̃_C/β_m in (0, β_m), 1 above, β_m = k/2.
FluxLimiter gamma_limiter(double k) {
  const double beta = std::max(0.5 * k, 1e-6);
  return [beta](double r) {
    if (r + 1.0 <= 0.0)
      return 0.0;
    const double nv = r / (r + 1.0);
    if (nv <= 0.0 || nv >= 1.0)
      return 0.0;
    return std::min(nv / beta, 1.0);
  };
}

void check_unit_interval(double v, const std::string &what) {
  if (!(v >= 0.0 && v <= 1.0)) {
    throw InputError("convection scheme " + what + ": parameter must be in [0, 1], got " +
                     std::to_string(v));
  }
}

} // namespace

void ConvectionSchemeRegistry::add(std::string name, int n_parameters, std::string doc,
                                   Factory factory) {
  entries_[std::move(name)] = Entry{n_parameters, std::move(doc), std::move(factory)};
}

std::vector<std::string> ConvectionSchemeRegistry::names() const {
  std::vector<std::string> out;
  for (const auto &[k, v] : entries_)
    out.push_back(k);
  return out;
}

const std::string &ConvectionSchemeRegistry::doc(const std::string &name) const {
  return entries_.at(name).doc;
}

std::unique_ptr<ConvectionScheme> ConvectionSchemeRegistry::create(std::string_view spec) const {
  std::istringstream in{std::string(spec)};
  std::string name;
  in >> name;
  const auto it = entries_.find(name);
  if (it == entries_.end()) {
    std::string list;
    for (const auto &n : names())
      list += (list.empty() ? "" : ", ") + n;
    throw InputError("unknown convection scheme '" + name + "' (valid: " + list +
                     "; did you mean '" + linalg::nearest_name(name, names()) + "'?)");
  }
  std::vector<double> params;
  for (double v = 0.0; in >> v;)
    params.push_back(v);
  if (!in.eof() || static_cast<int>(params.size()) != it->second.n_parameters) {
    throw InputError("convection scheme '" + std::string(spec) + "': '" + name + "' takes " +
                     std::to_string(it->second.n_parameters) + " numeric parameter(s)");
  }
  return it->second.factory(params);
}

void register_builtin_convection_schemes(ConvectionSchemeRegistry &reg) {
  using P = const std::vector<double> &;
  reg.add("upwind", 0, "first-order upwind", [](P) { return std::make_unique<Upwind>(); });
  reg.add("linear", 0, "distance-weighted linear interpolation",
          [](P) { return std::make_unique<Linear>(); });
  reg.add("central", 0, "gradient-corrected central differencing",
          [](P) { return std::make_unique<Blended>(1.0, "central"); });
  reg.add("blended", 1, "γ central + (1 − γ) upwind, γ ∈ [0, 1]", [](P p) {
    check_unit_interval(p[0], "blended");
    return std::make_unique<Blended>(p[0], "blended");
  });
  reg.add("linear_upwind", 0, "second-order upwind (gradient extrapolation)",
          [](P) { return std::make_unique<LinearUpwind>(); });
  reg.add("van_leer", 0, "TVD, van Leer (1974)",
          [](P) { return std::make_unique<Limited>("van_leer", van_leer); });
  reg.add("minmod", 0, "TVD, MINMOD (Roe 1986)",
          [](P) { return std::make_unique<Limited>("minmod", minmod); });
  reg.add("superbee", 0, "TVD, SUPERBEE (Roe 1985)",
          [](P) { return std::make_unique<Limited>("superbee", superbee); });
  reg.add("van_albada", 0, "TVD, van Albada et al. (1982)",
          [](P) { return std::make_unique<Limited>("van_albada", van_albada); });
  reg.add("mc", 0, "TVD, monotonised central (van Leer 1977)",
          [](P) { return std::make_unique<Limited>("mc", mc); });
  reg.add("limited_linear", 1, "TVD, OpenFOAM limitedLinear ψ = max(0, min(2r/k, 1))", [](P p) {
    check_unit_interval(p[0], "limited_linear");
    const double k = std::max(p[0], 1e-6);
    return std::make_unique<Limited>(
        "limited_linear", [k](double r) { return std::max(0.0, std::min(2.0 * r / k, 1.0)); });
  });
  reg.add("gamma", 1, "NVD Gamma scheme (Jasak 1996), k ∈ [0, 1]", [](P p) {
    check_unit_interval(p[0], "gamma");
    return std::make_unique<Limited>("gamma", gamma_limiter(p[0]));
  });
}

const ConvectionSchemeRegistry &convection_schemes() {
  static const ConvectionSchemeRegistry registry = [] {
    ConvectionSchemeRegistry r;
    register_builtin_convection_schemes(r);
    return r;
  }();
  return registry;
}

std::unique_ptr<ConvectionScheme> make_convection_scheme(std::string_view spec) {
  return convection_schemes().create(spec);
}

} // namespace vtank::fv
