#pragma once
// Torque-free asymmetric body cases shared by the unit (10^4 steps) and slow (10^5 steps) tests.
#include "vtank/rbd/body_integrators.hpp"
#include "vtank/rbd/predictor_corrector.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace vtank::rbd::cases {

inline MassProperties asymmetric_body() {
  MassProperties m;
  m.mass = 2.0;
  m.inertia_cg = Vec3(1.0, 2.0, 3.0).asDiagonal();
  return m;
}

inline BodyState spinning(const Vec3 &omega) {
  BodyState s;
  s.pose.orientation = quaternion_from_euler({0.3, -0.2, 0.7});
  s.velocity << 0.5, -0.1, 0.2, omega.x(), omega.y(), omega.z();
  return s;
}

struct Invariants {
  double energy;
  Vec3 angular_momentum;
  Vec3 linear_momentum;
};

inline Invariants invariants(const RigidBody &body, const BodyState &s) {
  return {body.kinetic_energy(s), body.angular_momentum_earth(s),
          body.mass_properties().mass * (s.pose.orientation * Vec3(s.velocity.head<3>()))};
}

/// RKMK4, h = 1e-3: energy and angular momentum drift < 1e-10 over n_steps.
inline void check_rk4_invariants(int n_steps) {
  const RigidBody body(asymmetric_body());
  BodyRk4 rk(body);
  const BodyState s0 = spinning(Vec3(0.4, 0.9, -0.6));
  rk.reset(0.0, s0);
  const Invariants i0 = invariants(body, s0);
  double energy_drift = 0.0, momentum_drift = 0.0, linear_drift = 0.0;
  for (int n = 0; n < n_steps; ++n) {
    rk.step(1e-3);
    if (n % 100 == 99) {
      const Invariants i = invariants(body, rk.y());
      energy_drift = std::max(energy_drift, std::abs(i.energy / i0.energy - 1.0));
      momentum_drift = std::max(momentum_drift, (i.angular_momentum - i0.angular_momentum).norm() /
                                                    i0.angular_momentum.norm());
      linear_drift = std::max(linear_drift, (i.linear_momentum - i0.linear_momentum).norm() /
                                                i0.linear_momentum.norm());
    }
  }
  EXPECT_LT(energy_drift, 1e-10);
  EXPECT_LT(momentum_drift, 1e-10);
  EXPECT_LT(linear_drift, 1e-10);
  std::printf("RKMK4 %d steps h=1e-3: energy drift %.2e, |H| drift %.2e\n", n_steps, energy_drift,
              momentum_drift);
}

/// Predictor–corrector, dt = 1e-3: energy error bounded (no growth) over n_steps.
inline void check_predictor_corrector_bounded(int n_steps) {
  // Trapezoidal rule: no secular drift, an O(dt^2) bounded oscillation of the invariants.
  const RigidBody body(asymmetric_body());
  CouplingOptions options;
  options.velocity_tolerance = options.angular_tolerance = 1e-13;
  PredictorCorrector pc(body, options);
  const BodyState s0 = spinning(Vec3(0.4, 0.9, -0.6));
  pc.reset(0.0, s0);
  const Invariants i0 = invariants(body, s0);
  std::vector<double> energy_error, momentum_error;
  for (int n = 0; n < n_steps; ++n) {
    pc.predict(1e-3);
    for (int i = 0; i < 30 && !pc.converged(); ++i)
      pc.correct();
    EXPECT_TRUE(pc.converged());
    pc.accept();
    if (n % 50 == 49) {
      const Invariants i = invariants(body, pc.state());
      energy_error.push_back(std::abs(i.energy / i0.energy - 1.0));
      momentum_error.push_back((i.angular_momentum - i0.angular_momentum).norm() /
                               i0.angular_momentum.norm());
    }
  }
  const auto quarter = energy_error.size() / 4;
  const double first = *std::max_element(energy_error.begin(), energy_error.begin() + quarter);
  const double last = *std::max_element(energy_error.end() - quarter, energy_error.end());
  const double max_momentum = *std::max_element(momentum_error.begin(), momentum_error.end());
  std::printf("PC %d steps dt=1e-3: energy error first quarter %.2e, last quarter %.2e, |H| "
              "%.2e\n",
              n_steps, first, last, max_momentum);
  EXPECT_LT(first, 1e-6);
  EXPECT_LT(last, 2.0 * first); // bounded: no growth over the run
  EXPECT_LT(max_momentum, 1e-3);
}

} // namespace vtank::rbd::cases
