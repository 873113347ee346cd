#include "vtank/linalg/smooth_solver.hpp"
#include "vtank/linalg/gauss_seidel.hpp"

#include "vtank/core/error.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

namespace vtank::linalg {

void SmoothSolver::sweep(const CsrMatrix &a, std::span<const double> b, bool forward) {
  detail::gauss_seidel_sweep(a, b, inv_diag_, x_, forward);
}

double SmoothSolver::residual_norm(const CsrMatrix &a, std::span<const double> b) const {
  const auto rp = pattern_->row_ptr();
  const auto cols = pattern_->local_cols();
  const auto vals = a.values();
  double r = 0.0;
  for (std::size_t i = 0; i < static_cast<std::size_t>(a.n_rows()); ++i) {
    double s = b[i];
    for (auto k = rp[i]; k < rp[i + 1]; ++k) {
      const auto ku = static_cast<std::size_t>(k);
      s -= vals[ku] * x_[static_cast<std::size_t>(cols[ku])];
    }
    r += std::abs(s);
  }
  detail::sum_over_ranks(*pattern_, &r, 1, "SmoothSolver");
  return r;
}

SolveReport SmoothSolver::solve(const CsrMatrix &a, std::span<const double> b, std::span<double> x,
                                const SolverOptions &o, std::string_view field) {
  const auto t0 = std::chrono::steady_clock::now();
  const auto n = static_cast<std::size_t>(a.n_rows());
  if (b.size() < n || x.size() < n)
    throw RunError("SmoothSolver::solve: vector size mismatch");
  if (pattern_ != a.shared_pattern()) {
    pattern_ = a.shared_pattern();
    halo_ = CsrHalo(*pattern_);
  }
  SolveReport rep;
  rep.field = std::string(field);
  rep.method = "symgs";
  rep.matrix_updated = true;
  x_.resize(n + static_cast<std::size_t>(pattern_->n_halo()));
  std::copy(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(n), x_.begin());
  halo_.exchange(x_);
  // Inverse diagonal, and OpenFOAM's normalisation factor Σ|A x − A x̄| + Σ|b − A x̄| with x̄
  // the mean of the initial guess (A x̄ = x̄ · row sum), in one pass over the matrix.
  inv_diag_.resize(n);
  const auto rp = pattern_->row_ptr();
  const auto cols = pattern_->local_cols();
  const auto vals = a.values();
  double sums[4] = {0.0, 0.0, 0.0, 0.0}; // Σx, then Σ|Ax − Ax̄|, Σ|b − Ax̄|, Σ|b − Ax|
  for (std::size_t i = 0; i < n; ++i)
    sums[0] += x_[i];
  detail::sum_over_ranks(*pattern_, sums, 1, "SmoothSolver");
  const double xbar = sums[0] / static_cast<double>(pattern_->n_global_rows());
  int zero_diag = 0;
  for (std::size_t i = 0; i < n; ++i) {
    double ax = 0.0, rowsum = 0.0;
    for (auto k = rp[i]; k < rp[i + 1]; ++k) {
      const auto ku = static_cast<std::size_t>(k);
      ax += vals[ku] * x_[static_cast<std::size_t>(cols[ku])];
      rowsum += vals[ku];
    }
    const double d = a.diag(static_cast<Index>(i));
    zero_diag += d == 0.0 ? 1 : 0;
    inv_diag_[i] = d != 0.0 ? 1.0 / d : 0.0;
    sums[1] += std::abs(ax - xbar * rowsum);
    sums[2] += std::abs(b[i] - xbar * rowsum);
    sums[3] += std::abs(b[i] - ax);
  }
  double flags[4] = {sums[1], sums[2], sums[3], static_cast<double>(zero_diag)};
  detail::sum_over_ranks(*pattern_, flags, 4, "SmoothSolver");
  if (flags[3] > 0.0)
    throw RunError("symgs solve for '" + rep.field + "': zero diagonal entry");
  const double norm_factor = flags[0] + flags[1] + 1e-20;
  rep.initial_residual = flags[2] / norm_factor;
  rep.final_residual = rep.initial_residual;
  if (!std::isfinite(rep.initial_residual))
    throw RunError("linear solve for '" + rep.field + "': matrix or source is not finite");
  auto done = [&](double r, int it) {
    return it >= o.min_iter && (r < o.tolerance || r < o.rel_tol * rep.initial_residual);
  };
  const auto t1 = std::chrono::steady_clock::now();
  rep.setup_seconds = std::chrono::duration<double>(t1 - t0).count();
  if (done(rep.initial_residual, 0)) {
    rep.converged = true;
    rep.reason = "initial residual below tolerance";
    return rep;
  }
  const int per_check = std::max(1, o.n_sweeps);
  int it = 0;
  while (it < o.max_iter) {
    const int sweeps = std::min(per_check, o.max_iter - it);
    for (int s = 0; s < sweeps; ++s) {
      sweep(a, b, true);
      halo_.exchange(x_);
      sweep(a, b, false);
      halo_.exchange(x_);
    }
    it += sweeps;
    rep.final_residual = residual_norm(a, b) / norm_factor;
    if (!std::isfinite(rep.final_residual))
      throw RunError("linear solve for '" + rep.field + "' diverged (NaN/Inf), symgs");
    if (done(rep.final_residual, it))
      break;
  }
  rep.iterations = it;
  rep.converged =
      rep.final_residual < o.tolerance || rep.final_residual < o.rel_tol * rep.initial_residual;
  rep.reason = rep.converged ? "converged" : "sweep cap reached";
  std::copy(x_.begin(), x_.begin() + static_cast<std::ptrdiff_t>(n), x.begin());
  rep.solve_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  return rep;
}

} // namespace vtank::linalg
