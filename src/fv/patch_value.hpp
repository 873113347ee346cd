#pragma once
/// Prescribed boundary values: constant, a function of position and time, or a time table.
#include "vtank/core/types.hpp"

#include <functional>
#include <vector>

namespace vtank::fv {

/// Piecewise-linear table value(t) (held constant outside the table). InputError unless the
/// times ascend strictly and the sizes match.
template <class T> class TimeTable {
public:
  TimeTable(std::vector<double> times, std::vector<T> values);
  [[nodiscard]] T operator()(double t) const;

private:
  std::vector<double> times_;
  std::vector<T> values_;
};

/// A boundary value v(x, t) [SI units of the field] at face centre x [m] and time t [s].
template <class T> class PatchValue {
public:
  using Function = std::function<T(const Vec3 &x, double t)>;
  /// Constant value (implicit so that `FixedValue<double>(1.0)` reads naturally).
  PatchValue(T constant) : fn_([constant](const Vec3 &, double) { return constant; }) {} // NOLINT
  /// Space- and time-dependent value.
  PatchValue(Function fn) : fn_(std::move(fn)) {} // NOLINT
  /// Uniform value from a time table.
  PatchValue(TimeTable<T> table) // NOLINT
      : fn_([table = std::move(table)](const Vec3 &, double t) { return table(t); }) {}
  /// Uniform value from a function of time.
  static PatchValue of_time(std::function<T(double)> f) {
    return PatchValue(Function([f = std::move(f)](const Vec3 &, double t) { return f(t); }));
  }
  [[nodiscard]] T operator()(const Vec3 &x, double t) const { return fn_(x, t); }

private:
  Function fn_;
};

extern template class TimeTable<double>;
extern template class TimeTable<Vec3>;

} // namespace vtank::fv
