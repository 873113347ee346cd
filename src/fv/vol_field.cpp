#include "vtank/fv/vol_field.hpp"

#include "vtank/core/error.hpp"

namespace vtank::fv {

template <class T>
VolField<T>::VolField(const FvMesh &fv, std::string name, T initial)
    : fv_(&fv), name_(std::move(name)), values_(uz(fv.n_total_cells()), initial),
      conditions_(fv.mesh().patches().size()), coeffs_(uz(fv.mesh().n_boundary_faces())),
      face_values_(uz(fv.mesh().n_boundary_faces()), initial) {
  // Faces of "empty" patches keep these coefficients (zero gradient) for the field's lifetime.
  const auto &m = fv.mesh();
  for (Index p = 0; p < static_cast<Index>(m.patches().size()); ++p) {
    if (!fv.is_empty_patch(p))
      continue;
    const auto &patch = m.patches()[uz(p)];
    for (Index f = patch.start; f < patch.end(); ++f) {
      coeffs_[boundary(f)] = {FieldTraits<T>::one(), FieldTraits<T>::zero(), FieldTraits<T>::zero(),
                              FieldTraits<T>::zero(), 0.0};
    }
  }
}

template <class T>
void VolField<T>::set_condition(const std::string &patch,
                                std::unique_ptr<BoundaryCondition<T>> bc) {
  const Index p = fv_->mesh().find_patch(patch);
  if (p < 0) {
    std::string names;
    for (const auto &pt : fv_->mesh().patches())
      names += (names.empty() ? "" : ", ") + pt.name;
    throw InputError(SourceLocation{"", 0, "boundary." + name_ + "." + patch},
                     "no patch '" + patch + "' in the mesh (patches: " + names + ")");
  }
  if (fv_->is_coupled_patch(p) || fv_->is_empty_patch(p)) {
    throw InputError(SourceLocation{"", 0, "boundary." + name_ + "." + patch},
                     "patch '" + patch + "' is of type '" + fv_->mesh().patches()[uz(p)].type +
                         "' and takes no condition");
  }
  conditions_[uz(p)] = std::move(bc);
}

template <class T> void VolField<T>::correct_boundary_conditions(double time) {
  time_ = time;
  constexpr int nc = FieldTraits<T>::n_components;
  fv_->exchange(std::span<double>(reinterpret_cast<double *>(values_.data()), values_.size() * nc),
                nc);
  const auto &m = fv_->mesh();
  std::vector<T> phi_p;
  for (Index p = 0; p < static_cast<Index>(conditions_.size()); ++p) {
    const auto &patch = m.patches()[uz(p)];
    const auto b0 = boundary(patch.start);
    if (fv_->is_coupled_patch(p)) {
      for (Index f = patch.start; f < patch.end(); ++f) {
        const double w = fv_->weight(f);
        face_values_[boundary(f)] =
            T(w * values_[uz(m.owner(f))] + (1.0 - w) * values_[uz(fv_->nbr(f))]);
      }
      continue;
    }
    if (fv_->is_empty_patch(p)) {
      for (Index f = patch.start; f < patch.end(); ++f)
        face_values_[boundary(f)] = values_[uz(m.owner(f))]; // coefficients set at construction
      continue;
    }
    if (!conditions_[uz(p)]) {
      throw InputError(SourceLocation{"", 0, "boundary." + name_ + "." + patch.name},
                       "field '" + name_ + "' has no boundary condition on patch '" + patch.name +
                           "'");
    }
    phi_p.resize(uz(patch.size));
    for (Index i = 0; i < patch.size; ++i)
      phi_p[uz(i)] = values_[uz(m.owner(patch.start + i))];
    conditions_[uz(p)]->evaluate(PatchContext{*fv_, p, time}, phi_p,
                                 std::span<FaceCoeffs<T>>(coeffs_.data() + b0, uz(patch.size)));
    for (Index i = 0; i < patch.size; ++i) {
      const auto &c = coeffs_[b0 + uz(i)];
      face_values_[b0 + uz(i)] = T(FieldTraits<T>::cmul(c.vi, phi_p[uz(i)]) + c.vb);
    }
  }
}

template <class T> void VolField<T>::store_old_time() {
  if (n_old_ >= 1)
    old_old_ = old_;
  old_ = values_;
  n_old_ = std::min(n_old_ + 1, 2);
}

template <class T> const std::vector<T> &VolField<T>::old_time(int level) const {
  if (n_old_ == 0)
    return values_;
  return (level >= 2 && n_old_ >= 2) ? old_old_ : old_;
}

template class VolField<double>;
template class VolField<Vec3>;

} // namespace vtank::fv
