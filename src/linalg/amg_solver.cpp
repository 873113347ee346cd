#include "vtank/linalg/amg_solver.hpp"

#include "vtank/core/error.hpp"
#include "vtank/linalg/value_fingerprint.hpp"

#include "vtank/linalg/gauss_seidel.hpp"
#include <algorithm>
#include <chrono>

#include <cmath>
#include <string>

namespace vtank::linalg {
namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

} // namespace

bool is_symmetric(const CsrMatrix &a) {
  const auto &p = a.pattern();
  const auto v = a.values();
  double bad = 0.0;
  for (Index f = 0; f < p.n_faces(); ++f) {
    const auto u = p.upper_pos(f), l = p.lower_pos(f);
    if (u < 0 || l < 0)
      continue;
    const double au = v[static_cast<std::size_t>(u)], al = v[static_cast<std::size_t>(l)];
    if (std::abs(au - al) > 1e-10 * std::max(std::abs(au), std::abs(al)))
      bad += 1.0;
  }
  detail::sum_over_ranks(p, &bad, 1, "AmgSolver");
  return bad == 0.0;
}

double AmgSolver::residual(const CsrMatrix &a, std::span<const double> b) {
  a.multiply(x_, r_);
  double s = 0.0;
  for (std::size_t i = 0; i < r_.size(); ++i) {
    r_[i] = b[i] - r_[i];
    s += std::abs(r_[i]);
  }
  detail::sum_over_ranks(a.pattern(), &s, 1, "AmgSolver");
  return s;
}

void AmgSolver::prepare(const CsrMatrix &a, const SolverOptions &o, SolveReport &rep) {
  const bool new_pattern = pattern_ != a.shared_pattern();
  if (new_pattern) {
    pattern_ = a.shared_pattern();
    halo_ = CsrHalo(*pattern_);
    const auto n = static_cast<std::size_t>(pattern_->n_rows());
    const auto nh = static_cast<std::size_t>(pattern_->n_halo());
    x_.assign(n + nh, 0.0);
    p_.assign(n + nh, 0.0);
    r_.assign(n, 0.0);
    q_.assign(n, 0.0);
  }
  const bool same_object = last_matrix_ == &a; // the hierarchy's fine level points to it
  bool changed = new_pattern || amg_.empty() || !same_object || last_state_ != a.state();
  last_matrix_ = &a;
  last_state_ = a.state();
  if (changed) {
    const std::uint64_t fp = fingerprint(a.values());
    if (!new_pattern && !amg_.empty() && same_object) {
      // Same values reassembled (e.g. PISO's second corrector): keep everything (all ranks
      // decide together).
      double differs = fp != last_fingerprint_ ? 1.0 : 0.0;
      detail::sum_over_ranks(a.pattern(), &differs, 1, "AmgSolver");
      changed = differs > 0.0;
    }
    last_fingerprint_ = fp;
  }
  rep.matrix_updated = changed;
  if (!changed)
    return;
  const bool rebuild = new_pattern || amg_.empty() || o.reuse_preconditioner <= 1 ||
                       ++changes_since_build_ >= o.reuse_preconditioner;
  // Checked whenever the aggregates are built (the first solve of every matrix, then every
  // reuse_preconditioner-th change): an equation that is not symmetric fails at its first solve.
  if (rebuild && !is_symmetric(a))
    throw RunError("linear solve for '" + rep.field + "': " + rep.method +
                   " needs a symmetric matrix (use solver = bicgstab or symgs)");
  if (rebuild) {
    amg_.build(a);
    changes_since_build_ = 0;
  } else {
    amg_.refresh(a);
  }
  rep.preconditioner_rebuilt = rebuild;
}

SolveReport AmgSolver::solve(const CsrMatrix &a, std::span<const double> b, std::span<double> x,
                             const SolverOptions &o, std::string_view field) {
  const auto t0 = std::chrono::steady_clock::now();
  const auto n = static_cast<std::size_t>(a.n_rows());
  if (b.size() < n || x.size() < n)
    throw RunError("AmgSolver::solve: vector size mismatch");
  const bool pcg = o.solver != "amg";
  SolveReport rep;
  rep.field = std::string(field);
  rep.method = pcg ? "cg+amg" : "amg";
  prepare(a, o, rep);
  const auto &p = a.pattern();
  std::copy(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(n), x_.begin());
  halo_.exchange(x_);
  // OpenFOAM's normalisation Σ|A x − A x̄| + Σ|b − A x̄| (x̄: mean of the initial guess).
  const auto rp = p.row_ptr();
  const auto vals = a.values();
  double sums[4] = {0.0, 0.0, 0.0, 0.0};
  for (std::size_t i = 0; i < n; ++i)
    sums[0] += x_[i];
  detail::sum_over_ranks(p, sums, 1, "AmgSolver");
  const double xbar = sums[0] / static_cast<double>(p.n_global_rows());
  // A x and the row sums in one pass over the matrix.
  const auto cols = p.local_cols();
  for (std::size_t i = 0; i < n; ++i) {
    double ax = 0.0, rowsum = 0.0;
    for (auto k = rp[i]; k < rp[i + 1]; ++k) {
      const double v = vals[static_cast<std::size_t>(k)];
      ax += v * x_[static_cast<std::size_t>(cols[static_cast<std::size_t>(k)])];
      rowsum += v;
    }
    r_[i] = b[i] - ax;
    sums[1] += std::abs(ax - xbar * rowsum);
    sums[2] += std::abs(b[i] - xbar * rowsum);
    sums[3] += std::abs(r_[i]);
  }
  detail::sum_over_ranks(p, sums + 1, 3, "AmgSolver");
  const double norm_factor = sums[1] + sums[2] + 1e-20;
  rep.initial_residual = sums[3] / norm_factor;
  rep.final_residual = rep.initial_residual;
  if (!std::isfinite(rep.initial_residual))
    throw RunError("linear solve for '" + rep.field + "': matrix or source is not finite");
  const auto t1 = std::chrono::steady_clock::now();
  rep.setup_seconds = std::chrono::duration<double>(t1 - t0).count();
  auto done = [&](double r, int it) {
    return it >= o.min_iter && (r < o.tolerance || r < o.rel_tol * rep.initial_residual);
  };
  if (done(rep.initial_residual, 0)) {
    rep.converged = true;
    rep.reason = "initial residual below tolerance";
    return rep;
  }
  int it = 0;
  double rz_old = 0.0;
  rep.reason = "iteration cap reached";
  while (it < o.max_iter) {
    const auto z = amg_.apply(r_); // M⁻¹ r, held by the hierarchy until the next cycle
    if (!pcg) {
      for (std::size_t i = 0; i < n; ++i)
        x_[i] += z[i];
      halo_.exchange(x_);
      ++it;
      rep.final_residual = residual(a, b) / norm_factor;
    } else {
      double rz = 0.0;
      for (std::size_t i = 0; i < n; ++i)
        rz += r_[i] * z[i];
      detail::sum_over_ranks(p, &rz, 1, "AmgSolver");
      const double beta = it == 0 ? 0.0 : rz / rz_old;
      for (std::size_t i = 0; i < n; ++i)
        p_[i] = z[i] + beta * p_[i];
      halo_.exchange(p_);
      // q = A p and p·q in one pass.
      double pq = 0.0;
      for (std::size_t i = 0; i < n; ++i) {
        double s = 0.0;
        for (auto k = rp[i]; k < rp[i + 1]; ++k)
          s += vals[static_cast<std::size_t>(k)] *
               p_[static_cast<std::size_t>(cols[static_cast<std::size_t>(k)])];
        q_[i] = s;
        pq += p_[i] * s;
      }
      detail::sum_over_ranks(p, &pq, 1, "AmgSolver");
      if (!(pq > 0.0) || !(rz > 0.0)) {
        rep.reason = "breakdown (p·Ap or r·z not positive)";
        break;
      }
      const double alpha = rz / pq;
      double r1 = 0.0;
      for (std::size_t i = 0; i < n; ++i) {
        x_[i] += alpha * p_[i];
        r_[i] -= alpha * q_[i];
        r1 += std::abs(r_[i]);
      }
      detail::sum_over_ranks(p, &r1, 1, "AmgSolver");
      rz_old = rz;
      ++it;
      rep.final_residual = r1 / norm_factor;
    }
    if (!std::isfinite(rep.final_residual))
      throw RunError("linear solve for '" + rep.field + "' diverged (NaN/Inf), " + rep.method);
    if (done(rep.final_residual, it)) {
      rep.reason = "converged";
      break;
    }
  }
  rep.iterations = it;
  // The residual of what is returned, computed explicitly.
  halo_.exchange(x_);
  rep.final_residual = residual(a, b) / norm_factor;
  rep.converged =
      rep.final_residual < o.tolerance || rep.final_residual < o.rel_tol * rep.initial_residual;
  std::copy(x_.begin(), x_.begin() + static_cast<std::ptrdiff_t>(n), x.begin());
  rep.solve_seconds = seconds_since(t1);
  return rep;
}

} // namespace vtank::linalg
