// SmoothSolver::solve_components: symmetric Gauss–Seidel on the three components of a vector
// equation in one pass over the matrix per sweep (smooth_solver.hpp).
#include "vtank/core/error.hpp"
#include "vtank/linalg/active_components.hpp"
#include "vtank/linalg/gauss_seidel.hpp"
#include "vtank/linalg/smooth_solver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

namespace vtank::linalg {
namespace {

/// Row i of a three-component system: f(k, c) for the entries left of the diagonal (value index
/// k, local column c), then g() for the diagonal, then f for the entries right of it, so that
/// every component accumulates in the order of the scalar loops (bit-identical results).
template <class Off, class Diag>
inline void for_row(const Position *rp, const Index *cols, const std::int64_t d, std::ptrdiff_t i,
                    Off &&f, Diag &&g) {
  for (auto k = rp[i]; k < d; ++k)
    f(k, cols[k]);
  g();
  for (auto k = static_cast<Position>(d + 1); k < rp[i + 1]; ++k)
    f(k, cols[k]);
}

/// One Gauss–Seidel sweep of NC interleaved components (x: NC per row, owned then halo;
/// inv: 1 / diagonal per component, 0 for a frozen component, which then stays unchanged).
template <int NC>
void sweep_nc(const CsrPattern &p, const double *vals, const double *diag, const double *b,
              const double *inv, double *x, bool forward) {
  const Position *rp = p.row_ptr().data();
  const Index *cols = p.local_cols().data();
  const auto n = static_cast<std::ptrdiff_t>(p.n_rows());
  auto row = [&](std::ptrdiff_t i) {
    const std::ptrdiff_t ik = NC * i;
    double s[NC];
    for (int k = 0; k < NC; ++k)
      s[k] = b[ik + k];
    for_row(
        rp, cols, p.diag_pos(static_cast<Index>(i)), i,
        [&](Position m, Index c) {
          const double v = vals[m];
          const double *xc = x + NC * static_cast<std::ptrdiff_t>(c);
          for (int k = 0; k < NC; ++k)
            s[k] -= v * xc[k];
        },
        [&] {
          for (int k = 0; k < NC; ++k)
            s[k] -= diag[ik + k] * x[ik + k];
        });
    for (int k = 0; k < NC; ++k)
      x[ik + k] += s[k] * inv[ik + k];
  };
  if (forward) {
    for (std::ptrdiff_t i = 0; i < n; ++i)
      row(i);
  } else {
    for (std::ptrdiff_t i = n - 1; i >= 0; --i)
      row(i);
  }
}

/// Σ_i |b − A x| per component (NC interleaved, halo of x current; not summed over ranks).
template <int NC>
void residual_nc(const CsrPattern &p, const double *vals, const double *diag, const double *b,
                 const double *x, double *r) {
  const Position *rp = p.row_ptr().data();
  const Index *cols = p.local_cols().data();
  const auto n = static_cast<std::ptrdiff_t>(p.n_rows());
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    double s[NC];
    for (int k = 0; k < NC; ++k)
      s[k] = b[NC * i + k];
    for_row(
        rp, cols, p.diag_pos(static_cast<Index>(i)), i,
        [&](Position m, Index c) {
          const double v = vals[m];
          for (int k = 0; k < NC; ++k)
            s[k] -= v * x[NC * static_cast<std::ptrdiff_t>(c) + k];
        },
        [&] {
          for (int k = 0; k < NC; ++k)
            s[k] -= diag[NC * i + k] * x[NC * i + k];
        });
    for (int k = 0; k < NC; ++k)
      r[k] += std::abs(s[k]);
  }
}

/// The sweeps of solve_components on the nc = NC gathered components: sweeps `per_check` at a
/// time, then the residual; a converged component is frozen (inverse diagonal 0), so it keeps
/// the sweeps and the result it would have had alone.
template <int NC> struct ComponentSweeps {
  const CsrPattern &p;
  const CsrHalo &halo;
  const double *vals, *diag, *b;
  double *inv, *x;
  std::size_t x_size;

  void run(const SolverOptions &o, SolveReport *rep, bool *running, const double *norm_factor) {
    const auto n = static_cast<std::size_t>(p.n_rows());
    auto done = [&](int k, double r, int it) {
      return it >= o.min_iter && (r < o.tolerance || r < o.rel_tol * rep[k].initial_residual);
    };
    auto freeze = [&](int k) {
      running[k] = false;
      for (std::size_t i = 0; i < n; ++i)
        inv[NC * i + static_cast<std::size_t>(k)] = 0.0;
    };
    for (int k = 0; k < NC; ++k) {
      if (running[k] && done(k, rep[k].initial_residual, 0)) {
        rep[k].converged = true;
        rep[k].reason = "initial residual below tolerance";
        freeze(k);
      }
    }
    const std::span<double> xs(x, x_size);
    const int per_check = std::max(1, o.n_sweeps);
    int it = 0;
    auto any = [&] {
      bool a = false;
      for (int k = 0; k < NC; ++k)
        a = a || running[k];
      return a;
    };
    while (any() && it < o.max_iter) {
      const int sweeps = std::min(per_check, o.max_iter - it);
      for (int s = 0; s < sweeps; ++s) {
        sweep_nc<NC>(p, vals, diag, b, inv, x, true);
        halo.exchange(xs, NC);
        sweep_nc<NC>(p, vals, diag, b, inv, x, false);
        halo.exchange(xs, NC);
      }
      it += sweeps;
      double r[NC] = {};
      residual_nc<NC>(p, vals, diag, b, x, r);
      detail::sum_over_ranks(p, r, NC, "SmoothSolver");
      for (int k = 0; k < NC; ++k) {
        if (!running[k])
          continue;
        rep[k].iterations = it;
        rep[k].final_residual = r[k] / norm_factor[k];
        if (!std::isfinite(rep[k].final_residual))
          throw RunError("linear solve for '" + rep[k].field + "' diverged (NaN/Inf), symgs");
        if (done(k, rep[k].final_residual, it))
          freeze(k);
      }
    }
  }
};

} // namespace

std::array<SolveReport, 3>
SmoothSolver::solve_components(const CsrMatrix &a, std::span<const double> diag,
                               std::span<const double> b, std::span<double> x,
                               std::array<bool, 3> active, const SolverOptions &o,
                               std::string_view field) {
  const auto t0 = std::chrono::steady_clock::now();
  const auto n = static_cast<std::size_t>(a.n_rows());
  if (b.size() < 3 * n || x.size() < 3 * n || diag.size() < 3 * n)
    throw RunError("SmoothSolver::solve_components: vector size mismatch");
  if (pattern_ != a.shared_pattern()) {
    pattern_ = a.shared_pattern();
    halo_ = CsrHalo(*pattern_);
  }
  const CsrPattern &p = *pattern_;
  std::array<SolveReport, 3> rep;
  for (std::size_t k = 0; k < 3; ++k) {
    rep[k].field = std::string(field) + "xyz"[k];
    rep[k].method = "symgs";
    rep[k].matrix_updated = active[k];
    rep[k].converged = !active[k];
    rep[k].reason = active[k] ? "" : "component not solved";
  }
  // Sweeps run in the caller's x when it has room for the halo rows (e.g. a cell field with
  // its halo cells), else in a copy.
  const std::size_t n_all = 3 * (n + static_cast<std::size_t>(p.n_halo()));
  const bool in_place = x.size() >= n_all;
  if (!in_place) {
    x3_.resize(n_all);
    std::copy(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(3 * n), x3_.begin());
  }
  const std::span<double> xs = in_place ? x.first(n_all) : std::span<double>(x3_);
  halo_.exchange(xs, 3);
  const Position *rp = p.row_ptr().data();
  const Index *cols = p.local_cols().data();
  const double *vals = a.values().data();
  // As SmoothSolver::solve per component: x̄, then Σ|Ax − Ax̄|, Σ|b − Ax̄|, Σ|b − Ax|.
  double xsum[3] = {0.0, 0.0, 0.0};
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < 3; ++k)
      xsum[k] += xs[3 * i + k];
  detail::sum_over_ranks(p, xsum, 3, "SmoothSolver");
  double xbar[3];
  for (std::size_t k = 0; k < 3; ++k)
    xbar[k] = xsum[k] / static_cast<double>(p.n_global_rows());
  inv3_.resize(3 * n);
  double flags[12] = {}; // per component: Σ|Ax − Ax̄|, Σ|b − Ax̄|, Σ|b − Ax|, zero diagonals
  for (std::size_t i = 0; i < n; ++i) {
    double ax[3] = {0.0, 0.0, 0.0}, rowsum[3] = {0.0, 0.0, 0.0};
    const auto ii = static_cast<std::ptrdiff_t>(i);
    for_row(
        rp, cols, p.diag_pos(static_cast<Index>(i)), ii,
        [&](Position k, Index c) {
          const double v = vals[k];
          for (std::size_t m = 0; m < 3; ++m) {
            ax[m] += v * xs[3 * static_cast<std::size_t>(c) + m];
            rowsum[m] += v;
          }
        },
        [&] {
          for (std::size_t m = 0; m < 3; ++m) {
            ax[m] += diag[3 * i + m] * xs[3 * i + m];
            rowsum[m] += diag[3 * i + m];
          }
        });
    for (std::size_t k = 0; k < 3; ++k) {
      const double d = diag[3 * i + k];
      flags[4 * k + 3] += d == 0.0 ? 1.0 : 0.0;
      inv3_[3 * i + k] = d != 0.0 && active[k] ? 1.0 / d : 0.0;
      flags[4 * k] += std::abs(ax[k] - xbar[k] * rowsum[k]);
      flags[4 * k + 1] += std::abs(b[3 * i + k] - xbar[k] * rowsum[k]);
      flags[4 * k + 2] += std::abs(b[3 * i + k] - ax[k]);
    }
  }
  detail::sum_over_ranks(p, flags, 12, "SmoothSolver");
  double norm_factor[3] = {1.0, 1.0, 1.0};
  for (std::size_t k = 0; k < 3; ++k) {
    if (!active[k])
      continue;
    if (flags[4 * k + 3] > 0.0)
      throw RunError("symgs solve for '" + rep[k].field + "': zero diagonal entry");
    norm_factor[k] = flags[4 * k] + flags[4 * k + 1] + 1e-20;
    rep[k].initial_residual = flags[4 * k + 2] / norm_factor[k];
    rep[k].final_residual = rep[k].initial_residual;
    if (!std::isfinite(rep[k].initial_residual))
      throw RunError("linear solve for '" + rep[k].field + "': matrix or source is not finite");
  }
  const auto t1 = std::chrono::steady_clock::now();
  const double setup = std::chrono::duration<double>(t1 - t0).count();
  // The sweeps read and update only the active components (a 2-D momentum equation sweeps two,
  // not three): gathered into nc consecutive values per row, unless all three are active.
  const detail::ActiveComponents ac(active);
  const std::size_t nc = ac.nc;
  SolveReport rc[3];
  bool run_c[3] = {false, false, false};
  double nf_c[3] = {1.0, 1.0, 1.0};
  for (std::size_t j = 0; j < nc; ++j) {
    rc[j] = rep[ac.comp[j]];
    run_c[j] = true;
    nf_c[j] = norm_factor[ac.comp[j]];
  }
  const std::size_t rows_all = n + static_cast<std::size_t>(p.n_halo());
  const double *dc = diag.data(), *bc = b.data();
  double *ic = inv3_.data(), *xc = xs.data();
  const bool gathered = nc > 0 && nc < 3;
  if (gathered) {
    diag_c_.resize(nc * n);
    b_c_.resize(nc * n);
    inv_c_.resize(nc * n);
    xc_.resize(nc * rows_all);
    ac.gather(diag, diag_c_, n);
    ac.gather(b, b_c_, n);
    ac.gather(inv3_, inv_c_, n);
    ac.gather(xs, xc_, rows_all); // the halo rows too: the sweeps read them
    dc = diag_c_.data();
    bc = b_c_.data();
    ic = inv_c_.data();
    xc = xc_.data();
  }
  if (nc == 1)
    ComponentSweeps<1>{p, halo_, vals, dc, bc, ic, xc, rows_all}.run(o, rc, run_c, nf_c);
  else if (nc == 2)
    ComponentSweeps<2>{p, halo_, vals, dc, bc, ic, xc, 2 * rows_all}.run(o, rc, run_c, nf_c);
  else if (nc == 3)
    ComponentSweeps<3>{p, halo_, vals, dc, bc, ic, xc, 3 * rows_all}.run(o, rc, run_c, nf_c);
  if (gathered)
    ac.scatter(xc_, xs, rows_all);
  for (std::size_t j = 0; j < nc; ++j)
    rep[ac.comp[j]] = rc[j];
  const double solve = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  for (std::size_t k = 0; k < 3; ++k) {
    if (!active[k])
      continue;
    if (rep[k].reason.empty()) {
      rep[k].converged = rep[k].final_residual < o.tolerance ||
                         rep[k].final_residual < o.rel_tol * rep[k].initial_residual;
      rep[k].reason = rep[k].converged ? "converged" : "sweep cap reached";
    }
    rep[k].setup_seconds = setup;
    rep[k].solve_seconds = solve;
    if (!in_place)
      for (std::size_t i = 0; i < n; ++i)
        x[3 * i + k] = x3_[3 * i + k];
  }
  return rep;
}

} // namespace vtank::linalg
