/// Equations of motion with constraint projection and reaction recovery (see rigid_body.hpp).
#include "vtank/rbd/rigid_body.hpp"

#include <Eigen/Cholesky>

namespace vtank::rbd {

RigidBody::RigidBody(MassProperties mass, Constraint constraint)
    : mass_(std::move(mass)), constraint_(std::move(constraint)) {
  mass_.validate();
  m_ = mass_.matrix();
  m_rb_ = mass_.rigid_body_matrix();
  m_inverse_ = Eigen::LLT<Mat6>(m_).solve(Mat6::Identity());
}

Dynamics RigidBody::evaluate(double t, const Pose &pose, const Vec6 &w,
                             const Vec6 &external) const {
  Dynamics d;
  if (constraint_.is_free_body()) {
    d.velocity = w;
    const BodyState state{pose, w};
    d.applied = loads_.total(t, state) + external;
    const Vec6 momentum = m_ * w;
    const Vec6 n = kirchhoff_coriolis(w, momentum, mass_.munk_moment ? momentum : m_rb_ * w,
                                      mass_.munk_moment);
    d.acceleration = m_inverse_ * (d.applied - n);
    d.quasi_acceleration = d.acceleration;
    d.reaction.setZero();
    return d;
  }
  Vec6 we = w, prescribed_acceleration;
  constraint_.enforce(t, we, prescribed_acceleration);
  const Mat6 g = constraint_.quasi_to_body(pose);
  d.velocity = g * we;
  const Vec6 bias = constraint_.quasi_to_body_rate(pose, we); // dG/dt w
  const BodyState state{pose, d.velocity};
  d.applied = loads_.total(t, state) + external;
  const Vec6 n =
      kirchhoff_coriolis(d.velocity, m_ * d.velocity, m_rb_ * d.velocity, mass_.munk_moment);
  d.quasi_acceleration = prescribed_acceleration;
  const int f = constraint_.n_free();
  if (f > 0) {
    using Small = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6>;
    using SmallVec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1>;
    Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, 6> j(6, f);
    int column = 0;
    int index[6];
    for (int k = 0; k < 6; ++k)
      if (constraint_.is_free(k)) {
        index[column] = k;
        j.col(column++) = g.col(k);
      }
    const Vec6 rhs = d.applied - n - m_ * (g * prescribed_acceleration + bias);
    const Small a = j.transpose() * m_ * j;
    const SmallVec qdd = Eigen::LLT<Small>(a).solve(SmallVec(j.transpose() * rhs));
    for (int c = 0; c < f; ++c)
      d.quasi_acceleration(index[c]) = qdd(c);
  }
  d.acceleration = g * d.quasi_acceleration + bias;
  d.reaction = m_ * d.acceleration + n - d.applied;
  return d;
}

void RigidBody::rates(double t, const Pose &pose, const Vec6 &w, const Vec6 &external,
                      Vec6 &velocity, Vec6 &quasi_acceleration) const {
  if (!constraint_.is_free_body()) {
    const Dynamics d = evaluate(t, pose, w, external);
    velocity = d.velocity;
    quasi_acceleration = d.quasi_acceleration;
    return;
  }
  velocity = w;
  Vec6 tau = external;
  const BodyState state{pose, w};
  loads_.accumulate(t, state, tau);
  // tau - N(nu) (kirchhoff_coriolis written out on 3-vectors: no 6-vector temporaries).
  Vec6 momentum;
  momentum.noalias() = m_ * w;
  const Vec3 v = w.head<3>(), omega = w.tail<3>();
  const Vec3 p = momentum.head<3>(), h = momentum.tail<3>();
  Vec3 p_moment = p;
  if (!mass_.munk_moment)
    p_moment.noalias() = m_rb_.topRows<3>() * w;
  tau.head<3>() -= omega.cross(p);
  tau.tail<3>() -= omega.cross(h) + v.cross(p_moment);
  quasi_acceleration.noalias() = m_inverse_ * tau;
}

BodyState RigidBody::consistent_state(double t, const Pose &pose, const Vec6 &w) const {
  if (constraint_.is_free_body())
    return {pose, w};
  Vec6 we = w, unused;
  constraint_.enforce(t, we, unused);
  return {pose, constraint_.quasi_to_body(pose) * we};
}

Vec3 RigidBody::angular_momentum_earth(const BodyState &state) const {
  // About the CG: I_G omega, rotated to earth axes.
  return state.pose.orientation * Vec3(mass_.inertia_cg * state.velocity.tail<3>());
}

} // namespace vtank::rbd
