#pragma once
/// Cell-centred field with boundary conditions, patch face values and old time levels.
#include "vtank/fv/boundary_condition.hpp"
#include "vtank/fv/field_traits.hpp"
#include "vtank/fv/fv_mesh.hpp"

#include <memory>
#include <span>
#include <string>
#include <vector>

namespace vtank::fv {

/// φ per cell (owned then halo cells) plus, per boundary face, its condition's linearisation
/// and face value. Processor-patch faces interpolate linearly to the halo cell; "empty" patches
/// hold the owner value. Every non-coupled, non-empty patch needs a condition before use.
template <class T> class VolField {
public:
  VolField(const FvMesh &fv, std::string name, T initial = FieldTraits<T>::zero());

  [[nodiscard]] const std::string &name() const { return name_; }
  [[nodiscard]] const FvMesh &fv_mesh() const { return *fv_; }
  [[nodiscard]] std::vector<T> &values() { return values_; }
  [[nodiscard]] const std::vector<T> &values() const { return values_; }
  [[nodiscard]] T &operator[](Index c) { return values_[static_cast<std::size_t>(c)]; }
  [[nodiscard]] const T &operator[](Index c) const { return values_[static_cast<std::size_t>(c)]; }

  /// Sets the condition of the named patch; InputError naming the valid patches otherwise.
  void set_condition(const std::string &patch, std::unique_ptr<BoundaryCondition<T>> bc);
  /// Sets the same condition factory on every non-coupled, non-empty patch.
  template <class F> void set_all_conditions(F make) {
    for (Index p = 0; p < static_cast<Index>(conditions_.size()); ++p) {
      if (!fv_->is_coupled_patch(p) && !fv_->is_empty_patch(p))
        conditions_[uz(p)] = make();
    }
  }
  [[nodiscard]] const BoundaryCondition<T> *condition(Index patch) const {
    return conditions_[uz(patch)].get();
  }

  /// Refreshes halo cells, then the coefficients and face values of every patch at time t [s].
  /// InputError if a patch lacks a condition.
  void correct_boundary_conditions(double time);
  [[nodiscard]] double time() const { return time_; }
  /// Coefficients / value of boundary face f (n_internal_faces() <= f < n_faces()).
  [[nodiscard]] const FaceCoeffs<T> &coeffs(Index f) const { return coeffs_[boundary(f)]; }
  [[nodiscard]] const T &boundary_value(Index f) const { return face_values_[boundary(f)]; }

  /// Old time levels: store_old_time() shifts φ → φ^o → φ^oo (call once per new time step).
  void store_old_time();
  /// φ^o (level 1) or φ^oo (level 2); falls back to the newest stored level.
  [[nodiscard]] const std::vector<T> &old_time(int level) const;
  [[nodiscard]] int n_old_levels() const { return n_old_; }
  /// Time derivative of the previous step for Crank–Nicolson (zero before the first step;
  /// allocated on first use, so steady and BDF runs do not carry it).
  [[nodiscard]] std::vector<T> &ddt0() {
    if (ddt0_.empty())
      ddt0_.assign(values_.size(), FieldTraits<T>::zero());
    return ddt0_;
  }
  /// Time step for which ddt0() was last brought up to date.
  [[nodiscard]] int ddt0_step() const { return ddt0_step_; }
  void set_ddt0_step(int step) { ddt0_step_ = step; }

private:
  static std::size_t uz(Index i) { return static_cast<std::size_t>(i); }
  [[nodiscard]] std::size_t boundary(Index f) const {
    return static_cast<std::size_t>(f - fv_->mesh().n_internal_faces());
  }
  const FvMesh *fv_;
  std::string name_;
  std::vector<T> values_;
  std::vector<std::unique_ptr<BoundaryCondition<T>>> conditions_;
  std::vector<FaceCoeffs<T>> coeffs_;
  std::vector<T> face_values_;
  std::vector<T> old_, old_old_, ddt0_;
  int n_old_ = 0;
  int ddt0_step_ = 0;
  double time_ = 0.0;
};

using ScalarField = VolField<double>;
using VectorField = VolField<Vec3>;
/// A value per face (all faces, internal then boundary), e.g. the volume flux F = u·S [m³/s].
using FaceScalars = std::vector<double>;

extern template class VolField<double>;
extern template class VolField<Vec3>;

} // namespace vtank::fv
