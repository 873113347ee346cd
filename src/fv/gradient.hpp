#pragma once
/// Cell gradients: Gauss with linear interpolation, least squares; optional cell or face limiter.
#include "vtank/fv/vol_field.hpp"

#include <array>
#include <string_view>

namespace vtank::fv {

/// Gradient scheme, read from names as in OpenFOAM's gradSchemes:
///   "gauss_linear" | "gauss_skew_corrected" | "least_squares" | "cell_limited <method> <k>" |
///   "face_limited <method> <k>"
/// k ∈ [0, 1]: 1 = strict bounding (Barth–Jespersen), 0 = unlimited.
/// Gauss: (∇φ)_P = Σ_f φ_f S_f / V_P with φ_f = w φ_P + (1 − w) φ_N (exact for linear φ on
/// parallelepipeds only; O(1) error where the line PN misses the face centre). Gauss skew
/// corrected: the face value moved from the intersection of PN with the face to the face centre
/// with the least-squares gradients, exact for linear φ on any mesh. Least squares: minimises Σ
/// |d|⁻² (φ_N − φ_P − ∇φ_P·d)² over face neighbours and boundary faces — exact for linear φ on any
/// mesh.
struct GradientScheme {
  enum class Method { gauss_linear, least_squares, gauss_skew_corrected };
  enum class Limiter { none, cell, face };
  Method method = Method::least_squares;
  Limiter limiter = Limiter::none;
  double k = 1.0;

  /// Parses a scheme name; InputError listing the valid forms otherwise.
  [[nodiscard]] static GradientScheme parse(std::string_view spec);
  /// Same method, limiter and k (the same gradient of the same field).
  [[nodiscard]] bool operator==(const GradientScheme &) const = default;
};

/// Gradient of a scalar (Vec3 per cell) or vector field (Mat3 per cell, row i = ∇ u_i), sized
/// n_total_cells() with halo cells exchanged. The field's boundary values must be current.
template <class T>
[[nodiscard]] std::vector<Gradient<T>> gradient(const VolField<T> &phi, const GradientScheme &s);

/// Component core: cell values (n_total_cells) and boundary-face values (n_boundary_faces).
/// On faces of "empty" patches the boundary value must be the owner cell's (as VolField keeps
/// it): the gradients do not read those entries but use the owner value there.
[[nodiscard]] std::vector<Vec3> gradient_of(const FvMesh &fv, std::span<const double> cells,
                                            std::span<const double> boundary,
                                            const GradientScheme &s);
/// Three components at once (cells: n_total_cells, boundary: n_boundary_faces values), row k of
/// each Mat3 = ∇ of component k; equal to three scalar gradient_of calls bit for bit, but the
/// unlimited schemes make one pass over the faces (faster than three). rows[k] false: row k is
/// zero and not computed (the out-of-plane velocity of a 2-D mesh, which is not solved).
[[nodiscard]] std::vector<Mat3> gradient_of(const FvMesh &fv, std::span<const Vec3> cells,
                                            std::span<const Vec3> boundary, const GradientScheme &s,
                                            std::array<bool, 3> rows = {true, true, true});
/// gradient() of a vector field for the components with rows[k] true (the others' rows zero).
[[nodiscard]] std::vector<Mat3> gradient(const VolField<Vec3> &u, const GradientScheme &s,
                                         std::array<bool, 3> rows);

} // namespace vtank::fv
