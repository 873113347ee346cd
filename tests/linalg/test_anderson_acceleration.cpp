// Anderson acceleration (anderson_acceleration.hpp): on a linear contraction x ← Mx + b with
// spectral radius 0.99 it converges in a few more iterations than the dimension, where the plain
// iteration is still far off (type II with full depth is GMRES-equivalent); depth 0 is the damped
// step exactly; mixes preserve every affine constraint the iterates satisfy; zero weights take
// entries out of the least squares; the growth safeguard drops the history; bad sizes and
// parameters are RunErrors.
#include "vtank/core/error.hpp"
#include "vtank/linalg/anderson_acceleration.hpp"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace vtank::linalg {
namespace {

/// G(x) = M x + b with M = Q diag(λ) Qᵀ, λ spread over [0.3, 0.99], Q a fixed orthogonal matrix.
struct LinearMap {
  int n;
  Eigen::MatrixXd m;
  Eigen::VectorXd b;
  explicit LinearMap(int size) : n(size) {
    Eigen::MatrixXd r(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        r(i, j) = std::sin(1.3 * i + 0.7 * j * j + 0.1);
    const Eigen::HouseholderQR<Eigen::MatrixXd> qr(r);
    const Eigen::MatrixXd q = qr.householderQ();
    Eigen::VectorXd lambda(n);
    for (int i = 0; i < n; ++i)
      lambda[i] = 0.3 + 0.69 * i / (n - 1);
    m = q * lambda.asDiagonal() * q.transpose();
    b = Eigen::VectorXd::LinSpaced(n, 1.0, 2.0);
  }
  [[nodiscard]] std::vector<double> operator()(const std::vector<double> &x) const {
    const Eigen::Map<const Eigen::VectorXd> xv(x.data(), n);
    const Eigen::VectorXd g = m * xv + b;
    return {g.data(), g.data() + n};
  }
  [[nodiscard]] Eigen::VectorXd fixed_point() const {
    return (Eigen::MatrixXd::Identity(n, n) - m).partialPivLu().solve(b);
  }
};

double error(const std::vector<double> &x, const Eigen::VectorXd &xs) {
  return (Eigen::Map<const Eigen::VectorXd>(x.data(), static_cast<long>(x.size())) - xs).norm() /
         xs.norm();
}

TEST(AndersonAcceleration, LinearContractionConvergesInAboutDimensionIterations) {
  const LinearMap g(8);
  const Eigen::VectorXd xs = g.fixed_point();
  const std::vector<double> w(8, 1.0);
  AndersonAcceleration aa(8, 1.0, 0.0, par::Communicator::serial());
  std::vector<double> x(8, 0.0), plain(8, 0.0);
  int k = 0;
  for (; k < 40 && error(x, xs) > 1e-10; ++k) {
    aa.mix(x, g(x), w);
    plain = g(plain);
  }
  std::printf("accelerated: %d iterations to 1e-10; plain after as many: %.3e\n", k,
              error(plain, xs));
  EXPECT_LE(k, 14); // n + 1 in exact arithmetic
  EXPECT_GT(error(plain, xs), 1e-2);
  EXPECT_EQ(aa.columns_used(), 8);
}

TEST(AndersonAcceleration, DepthZeroIsTheDampedStep) {
  const LinearMap g(5);
  const std::vector<double> w(5, 1.0);
  AndersonAcceleration aa(0, 0.6, 1.0, par::Communicator::serial());
  std::vector<double> x(5, 0.5);
  for (int k = 0; k < 4; ++k) {
    const auto gx = g(x);
    std::vector<double> expect(5);
    for (int i = 0; i < 5; ++i)
      expect[i] = x[i] + 0.6 * (gx[i] - x[i]);
    aa.mix(x, gx, w);
    for (int i = 0; i < 5; ++i)
      EXPECT_DOUBLE_EQ(x[i], expect[i]);
    EXPECT_EQ(aa.columns_used(), 0);
  }
}

TEST(AndersonAcceleration, MixesKeepAffineConstraintsOfTheIterates) {
  // G maps the hyperplane Σx = 1 into itself (M with zero column sums plus b with Σb = 1, then
  // projected): every mix of such iterates stays on it.
  const int n = 6;
  LinearMap g(n);
  const Eigen::MatrixXd p =
      Eigen::MatrixXd::Identity(n, n) - Eigen::MatrixXd::Constant(n, n, 1.0 / n);
  g.m = p * g.m;
  g.b = p * g.b + Eigen::VectorXd::Constant(n, 1.0 / n);
  const std::vector<double> w{1.0, 2.0, 0.5, 1.0, 3.0, 1.0};
  AndersonAcceleration aa(3, 1.0, 0.0, par::Communicator::serial());
  std::vector<double> x(n, 1.0 / n);
  x[0] += 0.3;
  x[1] -= 0.3;
  for (int k = 0; k < 10; ++k) {
    aa.mix(x, g(x), w);
    double sum = 0.0;
    for (double v : x)
      sum += v;
    EXPECT_NEAR(sum, 1.0, 1e-13) << "iteration " << k;
  }
}

TEST(AndersonAcceleration, ZeroWeightsLeaveEntriesOutOfTheLeastSquares) {
  // Entries 4..7 are a copy of 0..3 scaled by 1e6 with zero weight: the mixed values of 0..3
  // must be those of the 4-dimensional problem alone.
  const LinearMap g(4);
  AndersonAcceleration small(3, 1.0, 0.0, par::Communicator::serial());
  AndersonAcceleration padded(3, 1.0, 0.0, par::Communicator::serial());
  std::vector<double> xs(4, 0.0), xp(8, 0.0);
  const std::vector<double> ws(4, 1.0), wp{1.0, 1.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0};
  for (int k = 0; k < 6; ++k) {
    const auto gs = g(xs);
    std::vector<double> gp(8);
    for (int i = 0; i < 4; ++i) {
      gp[static_cast<std::size_t>(i)] = gs[static_cast<std::size_t>(i)];
      gp[static_cast<std::size_t>(i + 4)] = 1e6 * std::cos(k + i);
    }
    small.mix(xs, gs, ws);
    padded.mix(xp, gp, wp);
    for (std::size_t i = 0; i < 4; ++i)
      EXPECT_NEAR(xp[i], xs[i], 1e-12 * (1.0 + std::abs(xs[i])));
  }
}

TEST(AndersonAcceleration, GrowingResidualDropsTheHistory) {
  AndersonAcceleration aa(3, 1.0, 1.0, par::Communicator::serial());
  const std::vector<double> w(2, 1.0);
  std::vector<double> x{0.0, 0.0};
  aa.mix(x, std::vector<double>{1.0, 0.0}, w); // f = (1, 0)
  std::vector<double> g1{x[0] + 0.5, x[1]};    // ‖f‖ 0.5: shrinks, one column used
  aa.mix(x, g1, w);
  EXPECT_EQ(aa.columns_used(), 1);
  EXPECT_EQ(aa.restarts(), 0);
  std::vector<double> g2{x[0] + 2.0, x[1] + 2.0}; // grows: restart, plain step
  aa.mix(x, g2, w);
  EXPECT_EQ(aa.restarts(), 1);
  EXPECT_EQ(aa.columns_used(), 0);
  EXPECT_DOUBLE_EQ(x[0], g2[0]);
  EXPECT_DOUBLE_EQ(x[1], g2[1]);
}

TEST(AndersonAcceleration, BadSizesAndParametersAreRunErrors) {
  EXPECT_THROW(AndersonAcceleration(-1, 1.0, 1.0, par::Communicator::serial()), RunError);
  EXPECT_THROW(AndersonAcceleration(2, 0.0, 1.0, par::Communicator::serial()), RunError);
  EXPECT_THROW(AndersonAcceleration(2, 1.5, 1.0, par::Communicator::serial()), RunError);
  EXPECT_THROW(AndersonAcceleration(2, 1.0, -1.0, par::Communicator::serial()), RunError);
  AndersonAcceleration aa(2, 1.0, 1.0, par::Communicator::serial());
  std::vector<double> x(3, 0.0);
  EXPECT_THROW(aa.mix(x, std::vector<double>(2, 1.0), std::vector<double>(3, 1.0)), RunError);
  aa.mix(x, std::vector<double>(3, 1.0), std::vector<double>(3, 1.0));
  std::vector<double> y(4, 0.0);
  EXPECT_THROW(aa.mix(y, std::vector<double>(4, 1.0), std::vector<double>(4, 1.0)), RunError);
}

} // namespace
} // namespace vtank::linalg
