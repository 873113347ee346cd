#pragma once
/// Face-value schemes for convection, all applied as deferred corrections to upwind:
/// φ_f = φ_C + c(stencil), the upwind part implicit, c(·) explicit (Ferziger & Perić §5.4.2).
/// Registered by name (register_builtin_convection_schemes) and built from a one-line spec:
///   "upwind" | "linear" | "central" | "linear_upwind" | "blended <γ>" |
///   TVD: "van_leer" | "minmod" | "superbee" | "van_albada" | "mc" | "limited_linear <k>" |
///   NVD: "gamma <k>" (Jasak 1996).
#include <functional>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace vtank::fv {

/// One component at one face, oriented by the flux: C the upwind cell, D the downwind cell.
struct FaceStencil {
  double phi_c = 0.0, phi_d = 0.0;
  double grad_c_cd = 0.0; ///< ∇φ_C·(x_D − x_C)
  double grad_c_f = 0.0;  ///< ∇φ_C·(x_f − x_C)
  double grad_d_f = 0.0;  ///< ∇φ_D·(x_f − x_D)
  double w_c = 0.5;       ///< linear-interpolation weight of C
  /// Entries a scheme may read (ConvectionScheme::stencil_terms()); φ_C, φ_D and w_c always.
  enum Term : unsigned { grad_cd = 1U, grad_cf = 2U, grad_df = 4U, all_terms = 7U };
};

class ConvectionScheme {
public:
  virtual ~ConvectionScheme() = default;
  [[nodiscard]] virtual std::string name() const = 0;
  /// Whether the correction uses cell gradients (then the caller supplies them).
  [[nodiscard]] virtual bool needs_gradient() const { return true; }
  /// Gradient entries of the stencil that correction() reads (FaceStencil::Term bits); the
  /// caller may leave the others at 0. Default: all (a scheme that declares fewer must not read
  /// the rest, tests/fv/test_convection_stencil.cpp).
  [[nodiscard]] virtual unsigned stencil_terms() const { return FaceStencil::all_terms; }
  /// φ_f − φ_C, the explicit deferred correction to upwind.
  [[nodiscard]] virtual double correction(const FaceStencil &s) const = 0;
  /// out[k] = correction(s[k]) for the stencils of one face (the components of a vector
  /// field): one virtual call per face instead of one per component.
  virtual void corrections(std::span<const FaceStencil> s, std::span<double> out) const {
    for (std::size_t k = 0; k < s.size(); ++k)
      out[k] = correction(s[k]);
  }
};

/// A TVD flux limiter ψ(r) with r the Darwish–Moukalled gradient ratio
/// r = 2 ∇φ_C·d_CD/(φ_D − φ_C) − 1 (unstructured generalisation of the upwind-ratio).
using FluxLimiter = std::function<double(double r)>;

/// Name → factory(parameters) with a one-line doc; unknown names → InputError with the nearest.
class ConvectionSchemeRegistry {
public:
  using Factory = std::function<std::unique_ptr<ConvectionScheme>(const std::vector<double> &)>;
  void add(std::string name, int n_parameters, std::string doc, Factory factory);
  /// Builds from "name p1 p2 ..." (wrong parameter count or unknown name → InputError).
  [[nodiscard]] std::unique_ptr<ConvectionScheme> create(std::string_view spec) const;
  [[nodiscard]] std::vector<std::string> names() const;
  [[nodiscard]] const std::string &doc(const std::string &name) const;

private:
  struct Entry {
    int n_parameters;
    std::string doc;
    Factory factory;
  };
  std::map<std::string, Entry> entries_;
};

/// Adds the built-in schemes listed in the file comment.
void register_builtin_convection_schemes(ConvectionSchemeRegistry &registry);
/// The process-wide registry with the built-ins.
[[nodiscard]] const ConvectionSchemeRegistry &convection_schemes();
/// Shorthand: convection_schemes().create(spec).
[[nodiscard]] std::unique_ptr<ConvectionScheme> make_convection_scheme(std::string_view spec);

} // namespace vtank::fv
