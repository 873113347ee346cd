// Contract A integrators: observed order, dense output, event location, bookkeeping, errors.
#include "vtank/rbd/ode.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

namespace vtank::rbd {
namespace {

using State2 = Eigen::Matrix<double, 2, 1>;
using State1 = Eigen::Matrix<double, 1, 1>;

// y' = 1 + y^2, y(0) = 0: y = tan(t).
auto riccati = [](double, const State1 &y, State1 &dydt) { dydt(0) = 1.0 + y(0) * y(0); };
// y' = -2 t y^2, y(0) = 1: y = 1 / (1 + t^2) (nonlinear, non-autonomous).
auto rational = [](double t, const State1 &y, State1 &dydt) { dydt(0) = -2.0 * t * y(0) * y(0); };
// y' = y cos t, y(0) = 1: y = exp(sin t).
auto periodic_growth = [](double t, const State1 &y, State1 &dydt) {
  dydt(0) = y(0) * std::cos(t);
};
// Harmonic oscillator x'' = -x, x(0) = 1: x = cos t.
auto oscillator = [](double, const State2 &y, State2 &dydt) { dydt << y(1), -y(0); };

std::vector<double> observed_orders(const std::vector<double> &errors) {
  std::vector<double> orders;
  for (std::size_t i = 1; i < errors.size(); ++i)
    orders.push_back(std::log2(errors[i - 1] / errors[i]));
  return orders;
}

double rk4_error(double h) {
  auto rk = make_runge_kutta4<State1>(rational);
  rk.reset(0.0, State1(1.0));
  const int n = static_cast<int>(std::lround(2.0 / h));
  for (int i = 0; i < n; ++i)
    rk.step(h);
  return std::abs(rk.y()(0) - 1.0 / 5.0);
}

// DOPRI5 forced to fixed steps: tolerances so loose that every step is accepted, max_step = h.
double dopri_fixed_error(double h) {
  AdaptiveOptions options;
  options.rtol = 1e6;
  options.atol = 1e6;
  options.initial_step = h;
  options.max_step = h;
  auto dp = make_dormand_prince<State2>(oscillator, options);
  dp.reset(0.0, State2(1.0, 0.0));
  while (dp.step(10.0)) {
  }
  EXPECT_EQ(dp.n_steps(), std::lround(10.0 / h));
  return std::abs(dp.y()(0) - std::cos(10.0));
}

TEST(RungeKutta4, ObservedOrderIsFourOverFourRefinements) {
  std::vector<double> errors;
  for (double h : {0.1, 0.05, 0.025, 0.0125, 0.00625})
    errors.push_back(rk4_error(h));
  for (double p : observed_orders(errors))
    EXPECT_NEAR(p, 4.0, 0.1);
}

TEST(DormandPrince54, ObservedOrderIsFiveWithFixedSteps) {
  std::vector<double> errors;
  for (double h : {0.2, 0.1, 0.05, 0.025, 0.0125})
    errors.push_back(dopri_fixed_error(h));
  for (double p : observed_orders(errors))
    EXPECT_NEAR(p, 5.0, 0.1);
}

TEST(DormandPrince54, GlobalErrorFollowsTolerance) {
  // Ten periods of the oscillator: error within a small multiple of the tolerance and
  // decreasing roughly proportionally (tolerance proportionality, Hairer et al. II.4).
  std::vector<double> errors;
  for (double tol : {1e-6, 1e-8, 1e-10}) {
    AdaptiveOptions options;
    options.rtol = tol;
    options.atol = tol;
    auto dp = make_dormand_prince<State2>(oscillator, options);
    dp.reset(0.0, State2(1.0, 0.0));
    const double t_end = 20.0 * std::numbers::pi;
    while (dp.step(t_end)) {
    }
    EXPECT_EQ(dp.t(), t_end);
    errors.push_back(std::abs(dp.y()(0) - 1.0));
    EXPECT_LT(errors.back(), 100.0 * tol);
  }
  EXPECT_GT(errors[0] / errors[1], 10.0);
  EXPECT_GT(errors[1] / errors[2], 10.0);
}

TEST(DormandPrince54, DenseOutputMatchesSolutionInsideSteps) {
  AdaptiveOptions options;
  options.rtol = 1e-11;
  options.atol = 1e-11;
  auto dp = make_dormand_prince<State2>(oscillator, options);
  dp.reset(0.0, State2(1.0, 0.0));
  double max_error = 0.0;
  while (dp.step(10.0)) {
    EXPECT_EQ(dp.dense(dp.t()), dp.y());
    EXPECT_EQ(dp.dense(dp.t_previous()), dp.y_previous());
    for (double s : {0.13, 0.5, 0.77}) {
      const double t = dp.t_previous() + s * (dp.t() - dp.t_previous());
      max_error = std::max(max_error, std::abs(dp.dense(t)(0) - std::cos(t)));
    }
  }
  EXPECT_LT(max_error, 1e-9);
}

TEST(DormandPrince54, DenseOutputIsFourthOrderInsideOneStep) {
  // Local error of the continuous extension at mid-step ~ h^5 (order 4).
  std::vector<double> errors;
  for (double h : {0.2, 0.1, 0.05, 0.025, 0.0125}) {
    AdaptiveOptions options;
    options.rtol = options.atol = 1e6;
    options.initial_step = options.max_step = h;
    auto dp = make_dormand_prince<State1>(periodic_growth, options);
    dp.reset(1.0, State1(std::exp(std::sin(1.0))));
    dp.step(1.0 + h);
    const double t = 1.0 + 0.3 * h;
    errors.push_back(std::abs(dp.dense(t)(0) - std::exp(std::sin(t))));
  }
  for (double p : observed_orders(errors))
    EXPECT_NEAR(p, 5.0, 0.1);
}

TEST(RungeKutta4, HermiteDenseOutputInterpolatesEndsAndIsAccurate) {
  auto rk = make_runge_kutta4<State2>(oscillator);
  rk.reset(0.0, State2(1.0, 0.0));
  double max_error = 0.0;
  for (int i = 0; i < 100; ++i) {
    rk.step(0.01);
    EXPECT_EQ(rk.dense(rk.t()), rk.y());
    EXPECT_EQ(rk.dense(rk.t_previous()), rk.y_previous());
    const double t = rk.t_previous() + 0.5 * 0.01;
    max_error = std::max(max_error, std::abs(rk.dense(t)(0) - std::cos(t)));
  }
  EXPECT_LT(max_error, 1e-10);
}

TEST(LocateEvent, OscillatorZeroCrossingTo1e9Relative) {
  AdaptiveOptions options;
  options.rtol = 1e-12;
  options.atol = 1e-12;
  auto dp = make_dormand_prince<State2>(oscillator, options);
  dp.reset(0.0, State2(1.0, 0.0));
  auto position = [](double, const State2 &y) { return y(0); };
  std::vector<double> falling, rising;
  while (dp.step(8.0)) {
    if (auto t = locate_event(dp, position, -1, 1e-13))
      falling.push_back(*t);
    if (auto t = locate_event(dp, position, +1, 1e-13))
      rising.push_back(*t);
  }
  ASSERT_EQ(falling.size(), 2u); // pi/2, 5pi/2
  ASSERT_EQ(rising.size(), 1u);  // 3pi/2
  const double pi = std::numbers::pi;
  std::printf("event (DOPRI5, rtol 1e-12): t/t_exact - 1 = %.2e, %.2e, %.2e\n",
              falling[0] / (0.5 * pi) - 1.0, rising[0] / (1.5 * pi) - 1.0,
              falling[1] / (2.5 * pi) - 1.0);
  EXPECT_NEAR(falling[0] / (0.5 * pi), 1.0, 1e-9);
  EXPECT_NEAR(falling[1] / (2.5 * pi), 1.0, 1e-9);
  EXPECT_NEAR(rising[0] / (1.5 * pi), 1.0, 1e-9);

  auto rk = make_runge_kutta4<State2>(oscillator);
  rk.reset(0.0, State2(1.0, 0.0));
  std::optional<double> first;
  while (!first) {
    rk.step(0.01);
    first = locate_event(rk, position, 0, 1e-13);
  }
  std::printf("event (RK4, h = 0.01): t/t_exact - 1 = %.2e\n", *first / (0.5 * pi) - 1.0);
  EXPECT_NEAR(*first / (0.5 * pi), 1.0, 1e-9);
}

TEST(LocateEvent, FindsFirstOfTwoCrossingsInOneStepAndNoneWithoutSignChange) {
  // y = t over one RK4 step [0, 1]; g = (y - 0.3)(y - 0.6) has two roots inside the step and
  // the same sign at both ends.
  auto ramp = [](double, const State1 &, State1 &dydt) { dydt(0) = 1.0; };
  auto rk = make_runge_kutta4<State1>(ramp);
  rk.reset(0.0, State1(0.0));
  rk.step(1.0);
  auto g = [](double, const State1 &y) { return (y(0) - 0.3) * (y(0) - 0.6); };
  auto t = locate_event(rk, g, 0, 1e-14);
  ASSERT_TRUE(t.has_value());
  EXPECT_NEAR(*t, 0.3, 1e-13);
  auto t_rise = locate_event(rk, g, +1, 1e-14);
  ASSERT_TRUE(t_rise.has_value());
  EXPECT_NEAR(*t_rise, 0.6, 1e-13);
  auto never = [](double, const State1 &y) { return y(0) + 5.0; };
  EXPECT_FALSE(locate_event(rk, never, 0, 1e-12).has_value());
}

TEST(DormandPrince54, StopsExactlyAtLimitAndCountsEvaluations) {
  AdaptiveOptions options;
  auto dp = make_dormand_prince<State2>(oscillator, options);
  dp.reset(0.0, State2(1.0, 0.0));
  int calls = 0;
  while (dp.step(3.0)) {
    EXPECT_LE(dp.t(), 3.0);
    ++calls;
  }
  EXPECT_EQ(dp.t(), 3.0);
  EXPECT_FALSE(dp.step(3.0));
  EXPECT_EQ(calls, dp.n_steps());
  // FSAL: 1 at reset, 1 for the starting-step heuristic, 6 per trial step.
  EXPECT_EQ(dp.n_evaluations(), 2 + 6 * (dp.n_steps() + dp.n_rejected()));
  EXPECT_THROW(dp.step(1.0), std::invalid_argument);
}

TEST(DormandPrince54, DynamicStateAndTypeErasedFunctionWork) {
  OdeFunction<Eigen::VectorXd> f = [](double, const Eigen::VectorXd &y, Eigen::VectorXd &dydt) {
    dydt = -y;
  };
  AdaptiveOptions options;
  options.rtol = 1e-10;
  DormandPrince54<Eigen::VectorXd> dp(f, options);
  Eigen::VectorXd y0(3);
  y0 << 1.0, 2.0, 3.0;
  dp.reset(0.0, y0);
  while (dp.step(2.0)) {
  }
  EXPECT_LT((dp.y() - y0 * std::exp(-2.0)).norm(), 1e-9);

  RungeKutta4<Eigen::VectorXd> rk(f);
  rk.reset(0.0, y0);
  for (int i = 0; i < 200; ++i)
    rk.step(0.01);
  EXPECT_LT((rk.y() - y0 * std::exp(-2.0)).norm(), 1e-9);
}

TEST(DormandPrince54, BlowUpRaisesRunError) {
  auto blow_up = [](double, const State1 &y, State1 &dydt) { dydt(0) = y(0) * y(0); };
  AdaptiveOptions options;
  options.min_step = 1e-10;
  auto dp = make_dormand_prince<State1>(blow_up, options);
  dp.reset(0.0, State1(1.0)); // y = 1/(1 - t)
  EXPECT_THROW(
      {
        while (dp.step(2.0)) {
        }
      },
      RunError);
  AdaptiveOptions few;
  few.max_steps = 5;
  auto limited = make_dormand_prince<State2>(oscillator, few);
  limited.reset(0.0, State2(1.0, 0.0));
  EXPECT_THROW(
      {
        while (limited.step(100.0)) {
        }
      },
      RunError);
}

TEST(DormandPrince54, RejectsInvalidOptions) {
  AdaptiveOptions bad;
  bad.rtol = -1.0;
  EXPECT_THROW(make_dormand_prince<State1>(riccati, bad), InputError);
  AdaptiveOptions zero;
  zero.rtol = zero.atol = 0.0;
  EXPECT_THROW(make_dormand_prince<State1>(riccati, zero), InputError);
}

} // namespace
} // namespace vtank::rbd
