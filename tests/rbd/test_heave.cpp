// Forced heave mass–spring–damper with added mass: amplitude and phase vs the analytic
// steady state, and the observed order of every body integrator against the exact solution.
#include "vtank/rbd/body_integrators.hpp"
#include "vtank/rbd/predictor_corrector.hpp"
#include "vtank/rbd/standard_loads.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

namespace vtank::rbd {
namespace {

// (m + a) z'' + b z' + k z = F0 sin(Omega t), z(0) = z0, z'(0) = 0.
constexpr double m = 2.0, a = 1.0, b = 1.0, k = 30.0, f0 = 3.0, big_omega = 2.0, z0 = 0.1;

struct Exact {
  double amplitude, phase, sigma, omega_d, c1, c2;
  Exact() {
    const double mt = m + a;
    amplitude = f0 / std::hypot(k - mt * big_omega * big_omega, b * big_omega);
    phase = std::atan2(b * big_omega, k - mt * big_omega * big_omega);
    sigma = b / (2.0 * mt);
    omega_d = std::sqrt(k / mt - sigma * sigma);
    c1 = z0 + amplitude * std::sin(phase);
    c2 = (sigma * c1 - amplitude * big_omega * std::cos(phase)) / omega_d;
  }
  [[nodiscard]] double z(double t) const {
    return amplitude * std::sin(big_omega * t - phase) +
           std::exp(-sigma * t) * (c1 * std::cos(omega_d * t) + c2 * std::sin(omega_d * t));
  }
  [[nodiscard]] double w(double t) const {
    const double e = std::exp(-sigma * t), c = std::cos(omega_d * t), s = std::sin(omega_d * t);
    return amplitude * big_omega * std::cos(big_omega * t - phase) +
           e * (-sigma * (c1 * c + c2 * s) + omega_d * (-c1 * s + c2 * c));
  }
};

RigidBody heave_body(Constraint constraint = Constraint()) {
  MassProperties mp = MassProperties::box(m, 1.0, 0.5, 0.4);
  mp.added_mass(2, 2) = a;
  RigidBody body(mp, std::move(constraint));
  body.loads().add(std::make_unique<Gravity>(m, Vec3::Zero()));
  body.loads().add(std::make_unique<Buoyancy>(m / 1000.0, Vec3::Zero(), 1000.0));
  Mat3 c = Mat3::Zero();
  c(0, 0) = k;
  body.loads().add(std::make_unique<HydrostaticRestoring>(c, 0.0));
  Mat6 d = Mat6::Zero();
  d(2, 2) = b;
  body.loads().add(std::make_unique<LinearDamping>(d));
  body.loads().add(std::make_unique<FunctionLoad>("forcing", [](double t, const BodyState &) {
    return Wrench::force_at(Vec3(0.0, 0.0, f0 * std::sin(big_omega * t)), Vec3::Zero(),
                            Frame::earth);
  }));
  return body;
}

BodyState initial() {
  BodyState s;
  s.pose.position.z() = z0;
  return s;
}

double error_at(const BodyState &s, double t) {
  const Exact e;
  return std::hypot(s.pose.position.z() - e.z(t), s.velocity(2) - e.w(t));
}

std::vector<double> orders(const std::vector<double> &errors) {
  std::vector<double> p;
  for (std::size_t i = 1; i < errors.size(); ++i)
    p.push_back(std::log2(errors[i - 1] / errors[i]));
  return p;
}

void print_orders(const char *name, const std::vector<double> &p) {
  std::printf("%s observed orders:", name);
  for (double x : p)
    std::printf(" %.3f", x);
  std::printf("\n");
}

constexpr double t_end = 2.5;
const std::vector<double> steps{0.04, 0.02, 0.01, 0.005, 0.0025};

TEST(Heave, SteadyAmplitudeAndPhaseMatchAnalytic) {
  const RigidBody body = heave_body();
  AdaptiveOptions options;
  options.rtol = 1e-9;
  options.atol = 1e-11;
  const double period = 2.0 * std::numbers::pi / big_omega;
  const double t_fit = 40.0 * period; // transient decayed by exp(-sigma t) ~ 8e-10
  // Least squares of z = s sin + c cos over two periods sampled uniformly on dense output.
  double ss = 0.0, cc = 0.0;
  const int n = 400;
  BodyDopri5 fit(body, options);
  fit.reset(0.0, initial());
  int sample = 0;
  while (fit.step(t_fit + 2.0 * period)) {
    for (; sample < n; ++sample) {
      const double t = t_fit + 2.0 * period * sample / n;
      if (t > fit.t())
        break;
      if (t < fit.t_previous())
        continue;
      const double z = fit.dense(t).pose.position.z();
      ss += z * std::sin(big_omega * t);
      cc += z * std::cos(big_omega * t);
    }
  }
  ASSERT_EQ(sample, n);
  ss *= 2.0 / n;
  cc *= 2.0 / n;
  const Exact e;
  const double amplitude = std::hypot(ss, cc), phase = std::atan2(-cc, ss);
  std::printf("heave amplitude %.10f m (analytic %.10f, rel. error %.1e), phase %.10f rad "
              "(analytic %.10f, error %.1e)\n",
              amplitude, e.amplitude, amplitude / e.amplitude - 1.0, phase, e.phase,
              phase - e.phase);
  EXPECT_NEAR(amplitude / e.amplitude, 1.0, 1e-7);
  EXPECT_NEAR(phase, e.phase, 1e-7);
}

TEST(Heave, Rk4ObservedOrderIsFour) {
  for (const bool constrained : {false, true}) {
    // The constrained variant: heave only, in earth axes (independent-coordinate path).
    const RigidBody body = constrained
                               ? heave_body(Constraint(TranslationAxes::earth, RotationAxes::euler,
                                                       {false, false, true, false, false, false}))
                               : heave_body();
    std::vector<double> errors;
    for (double h : steps) {
      BodyRk4 rk(body);
      rk.reset(0.0, initial());
      const int n = static_cast<int>(std::lround(t_end / h));
      for (int i = 0; i < n; ++i)
        rk.step(h);
      errors.push_back(error_at(rk.y(), rk.t()));
    }
    print_orders(constrained ? "RKMK4 (heave-only constraint)" : "RKMK4 (free body)",
                 orders(errors));
    for (double p : orders(errors))
      EXPECT_NEAR(p, 4.0, 0.1) << (constrained ? "constrained" : "free");
  }
}

TEST(Heave, Dopri5ObservedOrderIsFiveWithFixedSteps) {
  constexpr double dopri_t_end = 5.0;
  const RigidBody body = heave_body();
  // Refinement ratio 1.5 (n = 160 ... 810 steps over 5 s): coarser steps are pre-asymptotic
  // (h omega_n > 0.1) and below h ~ 0.005 the 5th-order error (~1e-14) meets round-off.
  std::vector<double> errors, hs;
  for (int n : {160, 240, 360, 540, 810}) {
    const double h = dopri_t_end / n;
    AdaptiveOptions options;
    options.rtol = options.atol = 1e6;
    options.initial_step = options.max_step = h * (1.0 + 1e-12);
    BodyDopri5 dp(body, options);
    dp.reset(0.0, initial());
    while (dp.step(dopri_t_end)) {
    }
    EXPECT_EQ(dp.n_steps(), n);
    errors.push_back(error_at(dp.y(), dp.t()));
    hs.push_back(h);
  }
  std::vector<double> p;
  for (std::size_t i = 1; i < errors.size(); ++i)
    p.push_back(std::log(errors[i - 1] / errors[i]) / std::log(hs[i - 1] / hs[i]));
  print_orders("DOPRI5 fixed steps", p);
  for (double order : p)
    EXPECT_NEAR(order, 5.0, 0.1);
}

TEST(Heave, PredictorCorrectorObservedOrderIsTwo) {
  const RigidBody body = heave_body();
  CouplingOptions options;
  options.velocity_tolerance = options.angular_tolerance = 1e-14;
  std::vector<double> errors;
  for (double h : steps) {
    PredictorCorrector pc(body, options);
    pc.reset(0.0, initial());
    const int n = static_cast<int>(std::lround(t_end / h));
    for (int i = 0; i < n; ++i) {
      pc.predict(h);
      for (int it = 0; it < 60 && !pc.converged(); ++it)
        pc.correct();
      ASSERT_TRUE(pc.converged());
      pc.accept();
    }
    errors.push_back(error_at(pc.state(), pc.t()));
  }
  print_orders("predictor-corrector", orders(errors));
  for (double p : orders(errors))
    EXPECT_NEAR(p, 2.0, 0.1);
}

} // namespace
} // namespace vtank::rbd
