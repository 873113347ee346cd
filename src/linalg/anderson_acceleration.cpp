// Anderson acceleration (type II) with a ring of difference columns and an incrementally kept
// Gram matrix: one global reduction per mix.
#include "vtank/linalg/anderson_acceleration.hpp"

#include "vtank/core/error.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <string>

namespace vtank::linalg {
namespace {
std::size_t uz(int i) { return static_cast<std::size_t>(i); }

/// Directions of the Gram matrix with eigenvalue below this fraction of the largest are dropped
/// (singular values of ΔF below 1e-5 of the largest).
constexpr double relative_eigenvalue_floor = 1e-10;
} // namespace

AndersonAcceleration::AndersonAcceleration(int depth, double damping, double restart_growth,
                                           par::Communicator comm)
    : depth_(depth), damping_(damping), restart_growth_(restart_growth), comm_(comm) {
  if (depth < 0)
    throw RunError("anderson acceleration: depth " + std::to_string(depth) + " < 0");
  if (!(damping > 0.0 && damping <= 1.0))
    throw RunError("anderson acceleration: damping " + std::to_string(damping) + " not in (0, 1]");
  if (!(restart_growth >= 0.0))
    throw RunError("anderson acceleration: restart growth " + std::to_string(restart_growth) +
                   " < 0");
  gram_.assign(uz(depth * depth), 0.0);
}

void AndersonAcceleration::mix(std::span<double> x, std::span<const double> g,
                               std::span<const double> w) {
  const std::size_t n = x.size();
  if (g.size() != n || w.size() != n || (n_ != 0 && n != n_))
    throw RunError("anderson acceleration: sizes of x, G(x) and weights differ (" +
                   std::to_string(n) + ", " + std::to_string(g.size()) + ", " +
                   std::to_string(w.size()) + "; history " + std::to_string(n_) + ")");
  if (n_ == 0) {
    n_ = n;
    x_prev_.resize(n);
    f_prev_.resize(n);
    dx_.resize(n * uz(depth_));
    df_.resize(n * uz(depth_));
  }
  // One pass: the new difference columns in the ring, x_prev_ ← x_k, f_prev_ ← f_k, and the
  // local parts of one reduction: the new Gram row <ΔF_slot, ΔF_c>, the right side <ΔF_c, f_k>
  // and ‖f_k‖².
  const bool add_column = have_previous_ && depth_ > 0;
  const int slot = add_column ? (newest_ + 1) % depth_ : -1;
  if (add_column) {
    newest_ = slot;
    columns_ = std::min(columns_ + 1, depth_);
  }
  const int m = columns_;
  std::vector<double> dots(uz(2 * m + 1), 0.0);
  std::vector<const double *> df_columns(uz(m));
  for (int c = 0; c < m; ++c)
    df_columns[uz(c)] = df_.data() + uz(c) * n;
  double *dx_new = add_column ? dx_.data() + uz(slot) * n : nullptr;
  double *df_new = add_column ? df_.data() + uz(slot) * n : nullptr;
  double ff = 0.0;
  for (std::size_t j = 0; j < n; ++j) {
    const double f = g[j] - x[j];
    double dfs = 0.0;
    if (add_column) {
      dfs = f - f_prev_[j];
      dx_new[j] = x[j] - x_prev_[j];
      df_new[j] = dfs;
    }
    x_prev_[j] = x[j];
    f_prev_[j] = f;
    const double wj = w[j];
    ff += wj * f * f;
    for (int c = 0; c < m; ++c) {
      const double wd = wj * df_columns[uz(c)][j];
      dots[uz(c)] += wd * dfs;
      dots[uz(m + c)] += wd * f;
    }
  }
  dots[uz(2 * m)] = ff;
  comm_.allreduce(dots, par::ReduceOp::sum);
  const double previous_norm = last_norm_;
  last_norm_ = std::sqrt(dots[uz(2 * m)]);
  // Safeguard: a growing ‖f‖ means the columns no longer describe the local map.
  const bool restart =
      restart_growth_ > 0.0 && m > 0 && last_norm_ > restart_growth_ * previous_norm;
  if (add_column) {
    for (int c = 0; c < m; ++c) {
      gram_[uz(slot * depth_ + c)] = dots[uz(c)];
      gram_[uz(c * depth_ + slot)] = dots[uz(c)];
    }
  }
  // γ from the normal equations, small directions dropped (every rank computes the same γ).
  Eigen::VectorXd gamma = Eigen::VectorXd::Zero(m);
  if (m > 0 && !restart) {
    Eigen::MatrixXd a(m, m);
    Eigen::VectorXd b(m);
    for (int r = 0; r < m; ++r) {
      b[r] = dots[uz(m + r)];
      for (int c = 0; c < m; ++c)
        a(r, c) = gram_[uz(r * depth_ + c)];
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(a);
    const double largest = eig.eigenvalues().maxCoeff();
    for (int i = 0; i < m; ++i) {
      const double lambda = eig.eigenvalues()[i];
      if (largest > 0.0 && lambda > relative_eigenvalue_floor * largest) {
        const Eigen::VectorXd v = eig.eigenvectors().col(i);
        gamma += (v.dot(b) / lambda) * v;
      }
    }
  }
  used_ = restart ? 0 : m;
  if (restart) {
    columns_ = 0;
    newest_ = -1;
    ++restarts_;
  }
  // x_{k+1} = x_k + β f_k − Σ_c γ_c (ΔX_c + β ΔF_c), one pass.
  const double beta = damping_;
  std::vector<const double *> dx_columns(uz(used_));
  std::vector<double> gammas(uz(used_));
  for (int c = 0; c < used_; ++c) {
    dx_columns[uz(c)] = dx_.data() + uz(c) * n;
    gammas[uz(c)] = gamma[c];
  }
  for (std::size_t j = 0; j < n; ++j) {
    double v = x[j] + beta * f_prev_[j];
    for (int c = 0; c < used_; ++c)
      v -= gammas[uz(c)] * (dx_columns[uz(c)][j] + beta * df_columns[uz(c)][j]);
    x[j] = v;
  }
  have_previous_ = true;
}

} // namespace vtank::linalg
