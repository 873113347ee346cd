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
  /// True when the load is a constant force f [N] along earth +Z through the body point
  /// `point` (body axes relative to O [m]) for every t and state; LoadSet then sums such loads
  /// into one force and one moment arm instead of calling accumulate().
  [[nodiscard]] virtual bool constant_vertical_force(double &f, Vec3 &point) const {
    (void)f;
    (void)point;
    return false;
  }
  /// Non-null when the load is tau = -D nu with a constant D (body axes at O) for every t and
  /// state; LoadSet then sums such matrices and applies them once.
  [[nodiscard]] virtual const Mat6 *constant_linear_damping() const { return nullptr; }
};

/// Body components of the earth unit vector Z: the third row of T (body -> earth) for a unit
/// quaternion q, without forming the rotation.
inline Vec3 earth_z_in_body(const Quat &q) {
  return Vec3(2.0 * (q.x() * q.z() - q.w() * q.y()), 2.0 * (q.y() * q.z() + q.w() * q.x()),
              1.0 - 2.0 * (q.x() * q.x() + q.y() * q.y()));
}

/// Jacobian of a load by central differences on the manifold (step 1e-7 relative).
LoadJacobian numerical_jacobian(const Load &load, double t, const BodyState &state);

/// A set of loads owned by a body; their generalized forces add. Loads that declare
/// themselves constant vertical forces or constant linear damping are summed once at add()
/// (sum f_i z_b and (sum f_i c_i) x z_b; -(sum D_i) nu), so the per-evaluation cost does not
/// grow with them and needs no virtual call; the others are called in the order added.
class LoadSet {
public:
  Load &add(std::unique_ptr<Load> load);
  [[nodiscard]] Vec6 total(double t, const BodyState &state) const {
    Vec6 tau = Vec6::Zero();
    accumulate(t, state, tau);
    return tau;
  }
  /// Adds the generalized force of all loads (body axes at O) to tau.
  void accumulate(double t, const BodyState &state, Vec6 &tau) const {
    if (has_vertical_) {
      const Vec3 z = earth_z_in_body(state.pose.orientation);
      tau.head<3>() += vertical_force_ * z;
      tau.tail<3>() += vertical_moment_arm_.cross(z);
    }
    if (has_damping_)
      tau.noalias() -= damping_ * state.velocity;
    for (const Load *load : general_)
      load->accumulate(t, state, tau);
  }
  [[nodiscard]] std::size_t size() const { return loads_.size(); }
  [[nodiscard]] const Load &operator[](std::size_t i) const { return *loads_[i]; }

private:
  std::vector<std::unique_ptr<Load>> loads_;
  std::vector<const Load *> general_; // loads without a summed form
  bool has_vertical_ = false, has_damping_ = false;
  double vertical_force_ = 0.0;             // sum f_i [N]
  Vec3 vertical_moment_arm_ = Vec3::Zero(); // sum f_i c_i [N m]
  Mat6 damping_ = Mat6::Zero();             // sum D_i
};

} // namespace vtank::rbd
