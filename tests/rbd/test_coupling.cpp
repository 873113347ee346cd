// Predictor–corrector as used in fluid–body coupling: under-relaxation per DOF and its
// added-mass equivalent, and the added-mass instability of a light body.
#include "vtank/core/error.hpp"
#include "vtank/rbd/predictor_corrector.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace vtank::rbd {
namespace {

MassProperties diagonal_body() {
  MassProperties mp;
  mp.mass = 2.0;
  mp.inertia_cg = Vec3(0.5, 0.7, 0.9).asDiagonal();
  return mp;
}

TEST(Coupling, RelaxationAndAddedMassFormulasAreInverse) {
  for (double beta : {0.6, 0.8, 0.95, 1.0}) {
    const double a = added_mass_from_relaxation(3.0, beta);
    EXPECT_NEAR(relaxation_from_added_mass(3.0, a), beta, 1e-15);
  }
  EXPECT_THROW(added_mass_from_relaxation(3.0, 0.0), InputError);
  EXPECT_THROW(added_mass_from_relaxation(3.0, 1.2), InputError);
  CouplingOptions bad;
  bad.relaxation(2) = 0.0;
  const RigidBody body(diagonal_body());
  EXPECT_THROW(PredictorCorrector(body, bad), InputError);
}

TEST(Coupling, PerDofRelaxationEqualsItsAddedMassEquivalent) {
  const RigidBody body(diagonal_body());
  const Vec6 beta = (Vec6() << 0.8, 0.6, 0.6, 0.95, 0.85, 0.85).finished(); // thesis values
  Vec6 external;
  external << 3.0, -1.0, 2.0, 0.2, -0.1, 0.3;
  BodyState s0;
  s0.velocity << 1.0, 0.1, 0.0, 0.2, 0.3, -0.1;

  CouplingOptions by_beta;
  by_beta.relaxation = beta;
  CouplingOptions by_mass;
  const Mat6 m = body.mass_matrix();
  for (int k = 0; k < 6; ++k)
    by_mass.stabilising_added_mass(k, k) = added_mass_from_relaxation(m(k, k), beta(k));
  PredictorCorrector a(body, by_beta), b(body, by_mass), c(body);
  for (PredictorCorrector *pc : {&a, &b, &c}) {
    pc->reset(0.0, s0, external);
    pc->predict(0.01);
  }
  for (int it = 0; it < 3; ++it) {
    const Vec6 load = external * (1.0 + 0.1 * it);
    a.correct(load);
    b.correct(load);
    c.correct(load);
    c.relax(beta); // explicit relax() on an unrelaxed correction
    EXPECT_LT((a.state().velocity - b.state().velocity).norm(), 1e-14);
    EXPECT_LT((a.state().velocity - c.state().velocity).norm(), 1e-14);
    EXPECT_LT((a.state().pose.position - b.state().pose.position).norm(), 1e-15);
  }
}

TEST(Coupling, StabilisingAddedMassCuresTheLightBodyInstability) {
  // Heave of a body of mass m in a fluid whose force lags the iterate: F = F0 - a dw/dt with
  // dw/dt from the iterate, a / m = 5. The trapezoidal fixed point contracts by -a / (2 m):
  // unrelaxed it diverges, with beta = m / (m + a/2) (= added mass a/2) it converges at once.
  const RigidBody body(diagonal_body());
  const double m = 2.0, a = 10.0, f0 = 4.0, dt = 0.01;
  auto fluid = [&](const PredictorCorrector &pc, double w_n) {
    Vec6 f = Vec6::Zero();
    f(2) = f0 - a * (pc.state().velocity(2) - w_n) / dt;
    return f;
  };
  // Exact implicit solution: w = w_n + dt/2 (F0/m + (F0 - a (w - w_n)/dt)/m), w_n = 0.
  const double w_exact = dt * f0 / m / (1.0 + a / (2.0 * m));

  Vec6 f_start = Vec6::Zero();
  f_start(2) = f0;
  PredictorCorrector plain(body);
  plain.reset(0.0, BodyState{}, f_start);
  plain.predict(dt);
  double first_change = 0.0, last_change = 0.0;
  for (int it = 0; it < 8; ++it) {
    const double before = plain.state().velocity(2);
    plain.correct(fluid(plain, 0.0));
    last_change = std::abs(plain.state().velocity(2) - before);
    if (it == 0)
      first_change = last_change;
  }
  EXPECT_FALSE(plain.converged());
  EXPECT_GT(last_change, 100.0 * first_change); // |-2.5|^7 growth

  CouplingOptions stabilised;
  stabilised.stabilising_added_mass(2, 2) = a / 2.0;
  stabilised.velocity_tolerance = 1e-12;
  PredictorCorrector pc(body, stabilised);
  pc.reset(0.0, BodyState{}, f_start);
  pc.predict(dt);
  int iterations = 0;
  while (!pc.converged() && iterations < 10) {
    pc.correct(fluid(pc, 0.0));
    ++iterations;
  }
  EXPECT_LE(iterations, 3);
  EXPECT_NEAR(pc.state().velocity(2), w_exact, 1e-14);
}

TEST(Coupling, ForceCriterionAndStepProtocol) {
  const RigidBody body(diagonal_body());
  PredictorCorrector pc(body);
  Vec6 f = Vec6::Zero();
  f(0) = 10.0;
  pc.reset(0.0, BodyState{}, f);
  EXPECT_THROW(pc.correct(f), std::logic_error);
  pc.predict(0.1);
  EXPECT_FALSE(pc.converged());
  pc.correct(f);
  EXPECT_FALSE(pc.needs_new_loads(f * 1.4));
  EXPECT_TRUE(pc.needs_new_loads(f * 3.0));
  pc.correct(f);
  EXPECT_TRUE(pc.converged());
  pc.accept();
  EXPECT_DOUBLE_EQ(pc.t(), 0.1);
  EXPECT_NEAR(pc.state().velocity(0), 10.0 / 2.0 * 0.1, 1e-15); // constant force: exact
  EXPECT_NEAR(pc.state().pose.position.x(), 0.5 * 5.0 * 0.01, 1e-15);
}

} // namespace
} // namespace vtank::rbd
