#include "vtank/linalg/bicgstab_solver.hpp"

#include "vtank/core/error.hpp"
#include "vtank/linalg/active_components.hpp"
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

/// out = A y for NC interleaved components, A_k = off-diagonals of `vals` + diag[NC i + k]
/// (entries left of the diagonal, the diagonal, entries right of it: the same order for every
/// NC, so that one component of a 3-component product equals the scalar product bit for bit);
/// dot[k] += Σ rhat_k · out_k, and with SelfDot also dot[NC + k] += Σ out_k · out_k.
template <int NC, bool SelfDot = false>
void multiply(const CsrPattern &p, const double *vals, const double *diag, const double *y,
              double *out, const double *rhat, double *dot) {
  const Position *rp = p.row_ptr().data();
  const Index *cols = p.local_cols().data();
  const auto n = static_cast<std::ptrdiff_t>(p.n_rows());
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    double s[NC] = {};
    const auto dp = static_cast<Position>(p.diag_pos(static_cast<Index>(i)));
    for (auto m = rp[i]; m < dp; ++m)
      for (int k = 0; k < NC; ++k)
        s[k] += vals[m] * y[NC * static_cast<std::ptrdiff_t>(cols[m]) + k];
    for (int k = 0; k < NC; ++k)
      s[k] += diag[NC * i + k] * y[NC * i + k];
    for (auto m = dp + 1; m < rp[i + 1]; ++m)
      for (int k = 0; k < NC; ++k)
        s[k] += vals[m] * y[NC * static_cast<std::ptrdiff_t>(cols[m]) + k];
    for (int k = 0; k < NC; ++k) {
      out[NC * i + k] = s[k];
      dot[k] += rhat[NC * i + k] * s[k];
      if constexpr (SelfDot)
        dot[NC + k] += s[k] * s[k];
    }
  }
}

} // namespace

bool BicgstabSolver::needs_factor(const CsrMatrix &a, const SolverOptions &o, bool components) {
  // A factor of the other shape (scalar / three components) is never reused.
  const bool same_shape = precond_.is_factored() && components == last_was_components_;
  const bool same = same_shape && !components && last_matrix_ == &a && last_state_ == a.state();
  last_was_components_ = components;
  last_matrix_ = &a;
  last_state_ = a.state();
  matrix_changed_ = !same;
  if (same)
    return false;
  if (!same_shape || o.reuse_preconditioner <= 1 ||
      ++changes_since_factor_ >= o.reuse_preconditioner) {
    changes_since_factor_ = 0;
    return true;
  }
  return false;
}

template <int NC>
void BicgstabSolver::run(const CsrMatrix &a, const double *diag, std::span<const double> b,
                         std::span<double> x, const bool *active, const SolverOptions &o,
                         SolveReport *rep, bool factor_now) {
  const auto t0 = std::chrono::steady_clock::now();
  const CsrPattern &p = *pattern_;
  const auto n = static_cast<std::size_t>(p.n_rows());
  const auto nh = static_cast<std::size_t>(p.n_halo());
  const std::size_t nn = NC * n, nall = NC * (n + nh);
  // Serial: iterate in the caller's x; distributed: in a copy with room for the halo.
  double *xs = x.data();
  if (nh > 0) {
    x_.resize(nall);
    std::copy(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(nn), x_.begin());
    xs = x_.data();
    halo_.exchange(std::span<double>(x_), NC);
  }
  for (auto *w : {&r_, &rhat_, &p_, &v_, &t_})
    w->resize(nn); // every entry is written before it is read (p_, v_: first iteration)
  y_.resize(nall);
  const Position *rp = p.row_ptr().data();
  const Index *cols = p.local_cols().data();
  const double *vals = a.values().data();
  const double *bd = b.data();
  // OpenFOAM's normalisation with x̄ the mean of the initial guess (as SmoothSolver).
  double xsum[NC] = {};
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < NC; ++k)
      xsum[k] += xs[NC * i + k];
  detail::sum_over_ranks(p, xsum, NC, "BicgstabSolver");
  double xbars[NC];
  for (int k = 0; k < NC; ++k)
    xbars[k] = xsum[k] / static_cast<double>(p.n_global_rows());
  double sums[4 * NC] = {}; // per component: Σ|Ax − Ax̄|, Σ|b − Ax̄|, Σ|b − Ax|, (r, r)
  for (std::size_t i = 0; i < n; ++i) {
    double ax[NC] = {}, off = 0.0;
    const auto dp = static_cast<Position>(p.diag_pos(static_cast<Index>(i)));
    for (auto m = rp[i]; m < dp; ++m) {
      off += vals[m];
      for (int k = 0; k < NC; ++k)
        ax[k] += vals[m] * xs[NC * static_cast<std::size_t>(cols[m]) + k];
    }
    for (int k = 0; k < NC; ++k)
      ax[k] += diag[NC * i + k] * xs[NC * i + k];
    for (auto m = dp + 1; m < rp[i + 1]; ++m) {
      off += vals[m];
      for (int k = 0; k < NC; ++k)
        ax[k] += vals[m] * xs[NC * static_cast<std::size_t>(cols[m]) + k];
    }
    for (int k = 0; k < NC; ++k) {
      const std::size_t ik = NC * i + k;
      const double rs = off + diag[ik]; // row sum: A x̄ = x̄ · row sum
      const double xbar = xbars[k];
      const double r = bd[ik] - ax[k];
      r_[ik] = r;
      rhat_[ik] = r;
      sums[4 * k] += std::abs(ax[k] - xbar * rs);
      sums[4 * k + 1] += std::abs(bd[ik] - xbar * rs);
      sums[4 * k + 2] += std::abs(r);
      sums[4 * k + 3] += r * r;
    }
  }
  detail::sum_over_ranks(p, sums, 4 * NC, "BicgstabSolver");
  double nf[NC], rho[NC], rho_old[NC], alpha[NC], omega[NC], beta[NC];
  bool running[NC], restarted[NC];
  bool any = false;
  for (int k = 0; k < NC; ++k) {
    nf[k] = sums[4 * k] + sums[4 * k + 1] + 1e-20;
    rep[k].initial_residual = rep[k].final_residual = sums[4 * k + 2] / nf[k];
    rho[k] = sums[4 * k + 3];
    rho_old[k] = alpha[k] = omega[k] = 1.0;
    beta[k] = 0.0;
    restarted[k] = true;
    running[k] = active[k];
    if (!active[k])
      continue;
    if (!std::isfinite(rep[k].initial_residual))
      throw RunError("linear solve for '" + rep[k].field + "': matrix or source is not finite");
    if (o.min_iter == 0 && (rep[k].initial_residual < o.tolerance || sums[4 * k + 2] == 0.0)) {
      running[k] = false;
      rep[k].converged = true;
      rep[k].reason = "initial residual below tolerance";
    }
    any = any || running[k];
  }
  auto done = [&](int k, double res, int it) {
    return it >= o.min_iter &&
           (res < o.tolerance || res < o.rel_tol * rep[k].initial_residual || res == 0.0);
  };
  auto stop = [&](int k, double res, int it, const char *why) {
    running[k] = false;
    rep[k].final_residual = res;
    rep[k].iterations = it;
    rep[k].reason = why;
  };
  if (any && factor_now) {
    precond_.factor(a, std::span<const double>(diag, nn), NC,
                    o.preconditioner == "ilu" ? IluPreconditioner::Kind::ilu0
                                              : IluPreconditioner::Kind::dilu,
                    std::span<const bool>(active, static_cast<std::size_t>(NC)), rep[0].field);
  } else if (factor_now) {
    last_matrix_ = nullptr; // not factored now: the next solve of this matrix must factor
  }
  for (int k = 0; k < NC; ++k)
    rep[k].preconditioner_rebuilt = any && factor_now && active[k];
  const auto t1 = std::chrono::steady_clock::now();
  const double setup = std::chrono::duration<double>(t1 - t0).count();
  const auto restart = [&](int k) {
    // New shadow residual r̂ = r; ρ = (r, r) (summed below for all restarting components).
    for (std::size_t i = 0; i < n; ++i)
      rhat_[NC * i + static_cast<std::size_t>(k)] = r_[NC * i + static_cast<std::size_t>(k)];
  };
  int it = 0;
  while (any && it < o.max_iter) {
    ++it;
    // p = r + β (p − ω v); β = 0 after a (re)start (p = r in the first iteration, where p and
    // v hold no values yet).
    if (it == 1)
      std::copy(r_.begin(), r_.end(), p_.begin());
    else
      for (std::size_t i = 0; i < n; ++i)
        for (int k = 0; k < NC; ++k) {
          const std::size_t ik = NC * i + k;
          p_[ik] = r_[ik] + beta[k] * (p_[ik] - omega[k] * v_[ik]);
        }
    precond_.apply(a, p_.data(), y_.data());
    halo_.exchange(std::span<double>(y_), NC);
    double rv[NC] = {};
    multiply<NC>(p, vals, diag, y_.data(), v_.data(), rhat_.data(), rv);
    detail::sum_over_ranks(p, rv, NC, "BicgstabSolver");
    for (int k = 0; k < NC; ++k) {
      alpha[k] = 0.0;
      if (!running[k])
        continue;
      if (rv[k] == 0.0 || !std::isfinite(rho[k] / rv[k])) {
        if (restarted[k])
          stop(k, rep[k].final_residual, it, "breakdown");
        else
          restarted[k] = true; // restart below, with x and r unchanged in this iteration
        continue;
      }
      alpha[k] = rho[k] / rv[k];
    }
    // x += α y, s = r − α v (s in r_).
    double ns[NC] = {};
    for (std::size_t i = 0; i < n; ++i)
      for (int k = 0; k < NC; ++k) {
        const std::size_t ik = NC * i + k;
        xs[ik] += alpha[k] * y_[ik];
        r_[ik] -= alpha[k] * v_[ik];
        ns[k] += std::abs(r_[ik]);
      }
    detail::sum_over_ranks(p, ns, NC, "BicgstabSolver");
    bool half = false;
    for (int k = 0; k < NC; ++k) {
      if (!running[k] || alpha[k] == 0.0)
        continue;
      const double res = ns[k] / nf[k];
      if (!std::isfinite(res))
        throw RunError("linear solve for '" + rep[k].field + "' diverged (NaN/Inf), bicgstab");
      rep[k].final_residual = res;
      if (done(k, res, it))
        stop(k, res, it, "converged");
      else
        half = true;
    }
    double tt[2 * NC] = {};
    if (half) {
      precond_.apply(a, r_.data(), y_.data());
      halo_.exchange(std::span<double>(y_), NC);
      multiply<NC, true>(p, vals, diag, y_.data(), t_.data(), r_.data(), tt); // (t, s), (t, t)
      detail::sum_over_ranks(p, tt, 2 * NC, "BicgstabSolver");
    }
    for (int k = 0; k < NC; ++k) {
      const bool go = running[k] && alpha[k] != 0.0 && tt[NC + k] > 0.0;
      omega[k] = go ? tt[k] / tt[NC + k] : 0.0;
    }
    // x += ω y, r = s − ω t, and ‖r‖₁, (r̂, r) for the next iteration.
    double nr[2 * NC] = {};
    for (std::size_t i = 0; i < n; ++i)
      for (int k = 0; k < NC; ++k) {
        const std::size_t ik = NC * i + k;
        if (half) {
          xs[ik] += omega[k] * y_[ik];
          r_[ik] -= omega[k] * t_[ik];
        }
        nr[k] += std::abs(r_[ik]);
        nr[NC + k] += rhat_[ik] * r_[ik];
      }
    detail::sum_over_ranks(p, nr, 2 * NC, "BicgstabSolver");
    bool any_restart = false;
    any = false;
    for (int k = 0; k < NC; ++k) {
      if (!running[k])
        continue;
      const double res = nr[k] / nf[k];
      if (!std::isfinite(res))
        throw RunError("linear solve for '" + rep[k].field + "' diverged (NaN/Inf), bicgstab");
      rep[k].final_residual = res;
      if (done(k, res, it)) {
        stop(k, res, it, "converged");
        continue;
      }
      any = true;
      rho_old[k] = rho[k];
      rho[k] = nr[NC + k];
      if (alpha[k] != 0.0)
        restarted[k] = false;
      if (omega[k] == 0.0 || rho[k] == 0.0 || alpha[k] == 0.0) {
        restarted[k] = true;
        any_restart = true;
        restart(k);
        beta[k] = 0.0;
      } else {
        beta[k] = (rho[k] / rho_old[k]) * (alpha[k] / omega[k]);
      }
    }
    if (any_restart) {
      double rr[NC] = {};
      for (std::size_t i = 0; i < n; ++i)
        for (int k = 0; k < NC; ++k)
          rr[k] += r_[NC * i + k] * r_[NC * i + k];
      detail::sum_over_ranks(p, rr, NC, "BicgstabSolver");
      for (int k = 0; k < NC; ++k)
        if (running[k] && beta[k] == 0.0 && restarted[k])
          rho[k] = rr[k];
    }
  }
  // The residual of what is returned, computed explicitly.
  if (nh > 0)
    halo_.exchange(std::span<double>(x_), NC);
  double fr[NC] = {};
  double unused[NC] = {};
  multiply<NC>(p, vals, diag, xs, t_.data(), r_.data(), unused);
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < NC; ++k)
      fr[k] += std::abs(bd[NC * i + k] - t_[NC * i + k]);
  detail::sum_over_ranks(p, fr, NC, "BicgstabSolver");
  const double solve = seconds_since(t1);
  for (int k = 0; k < NC; ++k) {
    rep[k].setup_seconds = setup;
    rep[k].solve_seconds = solve;
    if (!active[k])
      continue;
    if (running[k]) { // the iteration cap
      rep[k].iterations = it;
      rep[k].reason = "iteration cap reached";
    }
    rep[k].final_residual = fr[k] / nf[k];
    if (!std::isfinite(rep[k].final_residual))
      throw RunError("linear solve for '" + rep[k].field + "' diverged (NaN/Inf), bicgstab");
    if (rep[k].reason != "initial residual below tolerance")
      rep[k].converged = rep[k].final_residual < o.tolerance ||
                         rep[k].final_residual < o.rel_tol * rep[k].initial_residual ||
                         fr[k] == 0.0;
  }
  if (nh > 0)
    for (std::size_t i = 0; i < nn; ++i)
      x[i] = x_[i];
}

SolveReport BicgstabSolver::solve(const CsrMatrix &a, std::span<const double> b,
                                  std::span<double> x, const SolverOptions &o,
                                  std::string_view field) {
  const auto n = static_cast<std::size_t>(a.n_rows());
  if (b.size() < n || x.size() < n)
    throw RunError("BicgstabSolver::solve: vector size mismatch");
  if (pattern_ != a.shared_pattern()) {
    pattern_ = a.shared_pattern();
    halo_ = CsrHalo(*pattern_);
    precond_ = IluPreconditioner{};
    last_matrix_ = nullptr;
  }
  SolveReport rep;
  rep.field = std::string(field);
  rep.method = o.solver + "+" + o.preconditioner;
  const bool fresh = needs_factor(a, o, false);
  rep.matrix_updated = matrix_changed_;
  diag1_.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    diag1_[i] = a.diag(static_cast<Index>(i));
  const bool active = true;
  run<1>(a, diag1_.data(), b, x, &active, o, &rep, fresh);
  return rep;
}

std::array<SolveReport, 3>
BicgstabSolver::solve_components(const CsrMatrix &a, std::span<const double> diag,
                                 std::span<const double> b, std::span<double> x,
                                 std::array<bool, 3> active, const SolverOptions &o,
                                 std::string_view field) {
  const auto n = static_cast<std::size_t>(a.n_rows());
  if (b.size() < 3 * n || x.size() < 3 * n || diag.size() < 3 * n)
    throw RunError("BicgstabSolver::solve_components: vector size mismatch");
  if (pattern_ != a.shared_pattern()) {
    pattern_ = a.shared_pattern();
    halo_ = CsrHalo(*pattern_);
    precond_ = IluPreconditioner{};
    last_matrix_ = nullptr;
  }
  std::array<SolveReport, 3> rep;
  const bool fresh = needs_factor(a, o, true);
  // The active components gathered into nc consecutive values per row (a 2-D momentum
  // equation iterates two, not three).
  const detail::ActiveComponents ac(active);
  for (std::size_t k = 0; k < 3; ++k) {
    rep[k].field = std::string(field) + "xyz"[k];
    rep[k].method = o.solver + "+" + o.preconditioner;
    rep[k].matrix_updated = active[k];
    rep[k].converged = !active[k];
    rep[k].reason = active[k] ? "" : "component not solved";
  }
  const std::size_t nc = ac.nc;
  if (nc == 0)
    return rep;
  const std::size_t nh = static_cast<std::size_t>(pattern_->n_halo());
  diag_c_.resize(nc * n);
  b_c_.resize(nc * n);
  x_c_.resize(nc * (n + nh));
  ac.gather(diag, diag_c_, n);
  ac.gather(b, b_c_, n);
  ac.gather(x, x_c_, n);
  SolveReport rc[3];
  for (std::size_t j = 0; j < nc; ++j)
    rc[j] = rep[ac.comp[j]];
  const bool all[3] = {true, true, true};
  const std::span<double> xc(x_c_);
  if (nc == 1)
    run<1>(a, diag_c_.data(), b_c_, xc, all, o, rc, fresh);
  else if (nc == 2)
    run<2>(a, diag_c_.data(), b_c_, xc, all, o, rc, fresh);
  else
    run<3>(a, diag_c_.data(), b_c_, xc, all, o, rc, fresh);
  for (std::size_t j = 0; j < nc; ++j)
    rep[ac.comp[j]] = rc[j];
  ac.scatter(x_c_, x, n);
  return rep;
}

} // namespace vtank::linalg
