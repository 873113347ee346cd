#pragma once
/// Loads: everything that pushes a body (gravity, buoyancy, hull, rudder, propeller, wind,
/// waves, the CFD force integration) returns a Wrench at a stated point and frame; the body
/// converts it to the generalized force at its reference point O in body axes.
#include "vtank/rbd/body_state.hpp"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace vtank::rbd {

/// Axes in which the components of a wrench (or a point) are given.
enum class Frame { earth, body };

/// Force [N] and moment [N m] about `point`. With frame == body the components are in body
/// axes and `point` is relative to O in body axes; with frame == earth the components are in
/// earth axes and `point` is an earth position.
struct Wrench {
  Vec3 force = Vec3::Zero();
  Vec3 moment = Vec3::Zero();
  Vec3 point = Vec3::Zero();
  Frame frame = Frame::body;

  /// Pure force through a point.
  static Wrench force_at(const Vec3 &force, const Vec3 &point, Frame frame) {
    return {force, Vec3::Zero(), point, frame};
  }
};

/// Generalized force (F, M_O) in body axes at the reference point O of a body at `pose`.
inline Vec6 generalized_force(const Wrench &wrench, const Pose &pose) {
  Vec6 tau;
  if (wrench.frame == Frame::body) {
    tau.head<3>() = wrench.force;
    tau.tail<3>() = wrench.moment + wrench.point.cross(wrench.force);
    return tau;
  }
  // Earth components: moment about O = M_P + (P - O) x F, then rotate into body axes.
  const Vec3 moment_o = wrench.moment + (wrench.point - pose.position).cross(wrench.force);
  const Quat to_body = pose.orientation.conjugate();
  tau.head<3>() = to_body * wrench.force;
  tau.tail<3>() = to_body * moment_o;
  return tau;
}

/// Derivative of a load's generalized force (body axes at O) with respect to the state
/// increment (dr_earth, theta_body, dnu): 6 x 12.
using LoadJacobian = Eigen::Matrix<double, 6, 12>;

/// Interface of every external action on a body.
class Load {
public:
  virtual ~Load() = default;
  /// The load at time t [s] for the body state.
  [[nodiscard]] virtual Wrench wrench(double t, const BodyState &state) const = 0;
  /// Analytic Jacobian of generalized_force(wrench(t, state)), when the load has one.
  [[nodiscard]] virtual std::optional<LoadJacobian> jacobian(double t,
                                                             const BodyState &state) const {
    (void)t;
    (void)state;
    return std::nullopt;
  }
  /// Short name for output columns and messages.
  [[nodiscard]] virtual std::string name() const = 0;
  /// Adds generalized_force(wrench(t, state), state.pose) to tau; loads on the hot path of
  /// system-based simulation override it to skip the Wrench round trip.
  virtual void accumulate(double t, const BodyState &state, Vec6 &tau) const {
    tau += generalized_force(wrench(t, state), state.pose);
  }
};

/// Jacobian of a load by central differences on the manifold (step 1e-7 relative).
LoadJacobian numerical_jacobian(const Load &load, double t, const BodyState &state);

/// A set of loads owned by a body; their generalized forces add.
class LoadSet {
public:
  Load &add(std::unique_ptr<Load> load);
  [[nodiscard]] Vec6 total(double t, const BodyState &state) const;
  [[nodiscard]] std::size_t size() const { return loads_.size(); }
  [[nodiscard]] const Load &operator[](std::size_t i) const { return *loads_[i]; }

private:
  std::vector<std::unique_ptr<Load>> loads_;
};

} // namespace vtank::rbd
