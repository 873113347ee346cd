// Long free runs (label slow: about 2 s optimised, minutes in Debug + ASan): torque-free
// invariants over 10^5 steps, and the orientation stays a rotation to round-off over 10^6
// steps of each body integrator.
#include "free_body_cases.hpp"
#include "vtank/rbd/body_integrators.hpp"
#include "vtank/rbd/predictor_corrector.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace vtank::rbd {
namespace {

MassProperties tumbling_body() {
  MassProperties mp = MassProperties::box(5.0, 1.0, 0.6, 0.3, Vec3(0.05, -0.02, 0.01));
  mp.added_mass.diagonal() << 0.5, 2.0, 3.0, 0.1, 0.2, 0.3;
  return mp;
}

BodyState tumbling_state() {
  BodyState s;
  s.pose.orientation = quaternion_from_euler({0.4, 1.2, -2.0});
  s.velocity << 0.3, -0.2, 0.1, 2.0, -3.0, 1.5;
  return s;
}

double orthonormality_error(const Quat &q) {
  const Mat3 r = q.toRotationMatrix();
  return (r.transpose() * r - Mat3::Identity()).cwiseAbs().maxCoeff();
}

TEST(LongRun, TorqueFreeRk4InvariantsOver1e5Steps) { cases::check_rk4_invariants(100000); }

TEST(LongRun, TorqueFreePredictorCorrectorBoundedOver1e5Steps) {
  cases::check_predictor_corrector_bounded(100000);
}

TEST(LongRun, Rk4QuaternionStaysUnitOverMillionSteps) {
  const RigidBody body(tumbling_body());
  BodyRk4 rk(body);
  rk.reset(0.0, tumbling_state());
  const double e0 = body.kinetic_energy(rk.y());
  double worst_norm = 0.0, worst_orthonormality = 0.0;
  for (int n = 0; n < 1000000; ++n) {
    rk.step(1e-4);
    if (n % 1000 == 999) {
      worst_norm = std::max(worst_norm, std::abs(rk.y().pose.orientation.norm() - 1.0));
      worst_orthonormality =
          std::max(worst_orthonormality, orthonormality_error(rk.y().pose.orientation));
    }
  }
  std::printf("RKMK4 1e6 steps: max | |q| - 1 | %.2e, max |R^T R - I| %.2e, energy drift %.2e\n",
              worst_norm, worst_orthonormality, std::abs(body.kinetic_energy(rk.y()) / e0 - 1.0));
  EXPECT_LT(worst_norm, 1e-12);
  EXPECT_LT(worst_orthonormality, 1e-12);
  EXPECT_LT(std::abs(body.kinetic_energy(rk.y()) / e0 - 1.0), 1e-9);
}

TEST(LongRun, PredictorCorrectorRotationStaysOrthonormalOverMillionSteps) {
  const RigidBody body(tumbling_body());
  PredictorCorrector pc(body);
  pc.reset(0.0, tumbling_state());
  double worst = 0.0;
  for (int n = 0; n < 1000000; ++n) {
    pc.predict(1e-4);
    pc.correct();
    pc.correct();
    pc.accept();
    if (n % 1000 == 999)
      worst = std::max(worst, orthonormality_error(pc.state().pose.orientation));
  }
  std::printf("predictor-corrector 1e6 steps: max |R^T R - I| %.2e\n", worst);
  EXPECT_LT(worst, 1e-12);
}

} // namespace
} // namespace vtank::rbd
