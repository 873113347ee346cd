/// Wrench transfer to the body reference point and load sets (see load.hpp).
#include "vtank/rbd/load.hpp"

#include "vtank/core/error.hpp"

namespace vtank::rbd {

LoadJacobian numerical_jacobian(const Load &load, double t, const BodyState &state) {
  LoadJacobian j;
  for (int k = 0; k < 12; ++k) {
    const double scale = k < 3   ? std::max(1.0, state.pose.position.norm())
                         : k < 6 ? 1.0
                                 : std::max(1.0, state.velocity.norm());
    const double h = 1e-7 * scale;
    BodyState plus = state, minus = state;
    if (k < 6) {
      Vec6 d = Vec6::Zero();
      d(k) = h;
      plus.pose = state.pose.plus(d);
      minus.pose = state.pose.plus(-d);
    } else {
      plus.velocity(k - 6) += h;
      minus.velocity(k - 6) -= h;
    }
    j.col(k) = (generalized_force(load.wrench(t, plus), plus.pose) -
                generalized_force(load.wrench(t, minus), minus.pose)) /
               (2.0 * h);
  }
  return j;
}

Load &LoadSet::add(std::unique_ptr<Load> load) {
  if (!load)
    throw InputError("LoadSet::add: null load");
  double f = 0.0;
  Vec3 point = Vec3::Zero();
  if (load->constant_vertical_force(f, point)) {
    has_vertical_ = true;
    vertical_force_ += f;
    vertical_moment_arm_ += f * point;
  } else if (const Mat6 *d = load->constant_linear_damping()) {
    has_damping_ = true;
    damping_ += *d;
  } else {
    general_.push_back(load.get());
  }
  loads_.push_back(std::move(load));
  return *loads_.back();
}

} // namespace vtank::rbd
