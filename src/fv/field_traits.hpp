#pragma once
/// Component-wise helpers so that scalar (double) and vector (Vec3) fields share one code path.
#include "vtank/core/types.hpp"

namespace vtank::fv {

template <class T> struct FieldTraits;

template <> struct FieldTraits<double> {
  static constexpr int n_components = 1;
  static double zero() { return 0.0; }
  static double one() { return 1.0; }
  static double component(double v, int) { return v; }
  static void set_component(double &v, int, double c) { v = c; }
  static double cmul(double a, double b) { return a * b; }
};

template <> struct FieldTraits<Vec3> {
  static constexpr int n_components = 3;
  static Vec3 zero() { return Vec3::Zero(); }
  static Vec3 one() { return Vec3::Ones(); }
  static double component(const Vec3 &v, int k) { return v[k]; }
  static void set_component(Vec3 &v, int k, double c) { v[k] = c; }
  static Vec3 cmul(const Vec3 &a, const Vec3 &b) { return a.cwiseProduct(b); }
};

/// Gradient type of a field of T: Vec3 for scalars, Mat3 (row i = ∇ of component i) for vectors.
template <class T> struct GradientOf;
template <> struct GradientOf<double> { using type = Vec3; };
template <> struct GradientOf<Vec3> { using type = Mat3; };
template <class T> using Gradient = typename GradientOf<T>::type;

/// (∇φ)·d for either gradient type.
inline double dot_grad(const Vec3 &g, const Vec3 &d) { return g.dot(d); }
inline Vec3 dot_grad(const Mat3 &g, const Vec3 &d) { return g * d; }

} // namespace vtank::fv
