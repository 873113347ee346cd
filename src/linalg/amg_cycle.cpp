// AmgHierarchy V-cycle and coarsest-level dense solve (amg.hpp).
#include "vtank/core/error.hpp"
#include "vtank/linalg/amg.hpp"
#include "vtank/linalg/gauss_seidel.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace vtank::linalg {
namespace {

constexpr GlobalIndex dense_limit = 3000; ///< largest coarsest level factorised densely
constexpr int coarsest_sweeps = 10;       ///< symmetric sweeps on a larger coarsest level
/// Over-correction of the piecewise-constant coarse correction: constant prolongation
/// underestimates smooth errors (Braess 1995, Computing 55; Notay 2010 §2). A fixed factor
/// below 2 keeps the cycle symmetric positive definite; 1.5 measured best with 1.0 and 1.8 on
/// the 2-D/3-D Poisson tests (128²: 49 -> 36 CG iterations to 1e-10) and the 64³ benchmark.
constexpr double correction_scale = 1.5;

void mpi_check(int rc, const char *what) {
  if (rc != MPI_SUCCESS)
    throw RunError(std::string("AmgHierarchy: ") + what + " failed");
}

/// One forward Gauss–Seidel sweep from x = 0 (halo values 0) fused with the residual of its
/// result. The sweep solves (D + L) x = b exactly, so b − A x = −U x; for a symmetric A the
/// entries of U are those of L transposed, so row i scatters −a_ik x_i to r_k for its owned
/// columns k < i once x_i is known: the residual costs no second pass over the matrix. The halo
/// columns' part (−Σ a_ih x_h, halo values exchanged after the sweep) is added by
/// add_halo_residual(). Owned columns sort as their rows; entries before the diagonal are the
/// owned columns k < i and possibly halo columns, whose x is still 0.
template <bool Halo>
void forward_sweep_residual(const CsrMatrix &a, std::span<const double> b,
                            std::span<const double> inv, std::span<double> x, std::span<double> r) {
  const auto &p = a.pattern();
  const Position *rp = p.row_ptr().data();
  const Index *cols = p.local_cols().data();
  const double *vals = a.values().data();
  double *xd = x.data(), *rd = r.data();
  const auto n = static_cast<std::ptrdiff_t>(p.n_rows());
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    const auto d = static_cast<Position>(p.diag_pos(static_cast<Index>(i)));
    double s = b[static_cast<std::size_t>(i)];
    for (auto k = rp[i]; k < d; ++k)
      s -= vals[k] * xd[cols[k]];
    const double xi = s * inv[static_cast<std::size_t>(i)];
    xd[i] = xi;
    rd[i] = 0.0;
    for (auto k = rp[i]; k < d; ++k) {
      if (!Halo || cols[k] < n)
        rd[cols[k]] -= vals[k] * xi;
    }
  }
}

/// r_i −= Σ_h a_ih x_h over the halo columns of the rows that have any (current halo values).
void add_halo_residual(const CsrMatrix &a, std::span<const Index> halo_rows,
                       std::span<const double> x, std::span<double> r) {
  const auto &p = a.pattern();
  const Position *rp = p.row_ptr().data();
  const Index *cols = p.local_cols().data();
  const double *vals = a.values().data();
  const Index n = p.n_rows();
  for (const Index i : halo_rows) {
    double s = 0.0;
    for (auto k = rp[i]; k < rp[i + 1]; ++k)
      if (cols[k] >= n)
        s -= vals[k] * x[static_cast<std::size_t>(cols[k])];
    r[static_cast<std::size_t>(i)] += s;
  }
}

/// One backward Gauss–Seidel sweep fused with the residual of its result: with δ the change of
/// x by the sweep, b − A x = −L δ − Σ_h a_ih δ_h (each row was solved exactly against the
/// already-updated rows above it), so for a symmetric A row i scatters −a_ik δ_i to r_k for its
/// owned columns k > i once δ_i is known. The halo part is added by add_halo_residual() on the
/// halo changes δ_h (halo values replaced by the changes after the exchange).
template <bool Halo>
void backward_sweep_residual(const CsrMatrix &a, std::span<const double> b,
                             std::span<const double> inv, std::span<double> x,
                             std::span<double> r) {
  const auto &p = a.pattern();
  const Position *rp = p.row_ptr().data();
  const Index *cols = p.local_cols().data();
  const double *vals = a.values().data();
  double *xd = x.data(), *rd = r.data();
  const auto n = static_cast<std::ptrdiff_t>(p.n_rows());
  for (std::ptrdiff_t i = n - 1; i >= 0; --i) {
    double s = b[static_cast<std::size_t>(i)];
    for (auto k = rp[i]; k < rp[i + 1]; ++k)
      s -= vals[k] * xd[cols[k]];
    const double delta = s * inv[static_cast<std::size_t>(i)];
    xd[i] += delta;
    rd[i] = 0.0;
    const auto d = static_cast<Position>(p.diag_pos(static_cast<Index>(i)));
    for (auto k = d + 1; k < rp[i + 1]; ++k) {
      if (!Halo || cols[k] < n)
        rd[cols[k]] -= vals[k] * delta;
    }
  }
}

} // namespace

void AmgHierarchy::factor_coarsest() {
  const Level &c = levels_.back();
  const CsrPattern &p = *c.pattern;
  const bool dist = p.is_distributed();
  const auto n = static_cast<int>(p.n_global_rows());
  coarsest_.ldl.clear();
  if (p.n_global_rows() > dense_limit) {
    // Coarsening stalled (no negative couplings left): sweeps instead of a dense factor.
    coarsest_.n = -1;
    return;
  }
  const auto rp = p.row_ptr();
  const auto vals = c.a->values();
  // Entries as (global row, global column, value) triples, gathered on every rank.
  std::vector<double> mine;
  mine.reserve(static_cast<std::size_t>(3 * p.nnz()));
  for (Index i = 0; i < p.n_rows(); ++i) {
    for (auto k = rp[static_cast<std::size_t>(i)]; k < rp[static_cast<std::size_t>(i) + 1]; ++k) {
      mine.push_back(static_cast<double>(p.global_of(i)));
      mine.push_back(static_cast<double>(p.global_col(k)));
      mine.push_back(vals[static_cast<std::size_t>(k)]);
    }
  }
  std::vector<double> all;
  coarsest_.n = n;
  if (dist) {
    const MPI_Comm comm = p.layout().comm;
    int size = 1;
    MPI_Comm_size(comm, &size);
    std::vector<int> cnt(static_cast<std::size_t>(size)), dsp(cnt.size(), 0);
    int m = static_cast<int>(mine.size());
    mpi_check(MPI_Allgather(&m, 1, MPI_INT, cnt.data(), 1, MPI_INT, comm), "MPI_Allgather");
    for (std::size_t r = 1; r < cnt.size(); ++r)
      dsp[r] = dsp[r - 1] + cnt[r - 1];
    all.resize(static_cast<std::size_t>(dsp.back() + cnt.back()));
    mpi_check(MPI_Allgatherv(mine.data(), m, MPI_DOUBLE, all.data(), cnt.data(), dsp.data(),
                             MPI_DOUBLE, comm),
              "MPI_Allgatherv");
    int rows = static_cast<int>(p.n_rows());
    coarsest_.counts.assign(cnt.size(), 0);
    coarsest_.displs.assign(cnt.size(), 0);
    mpi_check(MPI_Allgather(&rows, 1, MPI_INT, coarsest_.counts.data(), 1, MPI_INT, comm),
              "MPI_Allgather");
    for (std::size_t r = 1; r < cnt.size(); ++r)
      coarsest_.displs[r] = coarsest_.displs[r - 1] + coarsest_.counts[r - 1];
  } else {
    all = std::move(mine);
  }
  const auto nu = static_cast<std::size_t>(n);
  auto &m = coarsest_.ldl;
  m.assign(nu * nu, 0.0);
  for (std::size_t e = 0; e + 2 < all.size(); e += 3)
    m[static_cast<std::size_t>(all[e]) * nu + static_cast<std::size_t>(all[e + 1])] += all[e + 2];
  // LDL^T without pivoting (symmetric positive semi-definite): lower triangle holds L, the
  // diagonal 1/D. A pivot below 1e-10 of its original diagonal is a null direction (closed
  // domain): D⁺ = 0 there and its column of L is zero.
  std::vector<double> d(nu, 0.0), orig(nu);
  for (std::size_t j = 0; j < nu; ++j)
    orig[j] = m[j * nu + j];
  for (std::size_t j = 0; j < nu; ++j) {
    double dj = m[j * nu + j];
    for (std::size_t k = 0; k < j; ++k)
      dj -= m[j * nu + k] * m[j * nu + k] * d[k];
    const bool null = !(dj > 1e-10 * std::abs(orig[j]));
    d[j] = null ? 0.0 : dj;
    for (std::size_t i = j + 1; i < nu; ++i) {
      if (null) {
        m[i * nu + j] = 0.0;
        continue;
      }
      double s = m[i * nu + j];
      for (std::size_t k = 0; k < j; ++k)
        s -= m[i * nu + k] * m[j * nu + k] * d[k];
      m[i * nu + j] = s / dj;
    }
    m[j * nu + j] = null ? 0.0 : 1.0 / dj;
  }
  coarsest_.rhs.assign(nu, 0.0);
}

void AmgHierarchy::solve_coarsest(Level &c) {
  const CsrPattern &p = *c.pattern;
  if (coarsest_.n < 0) {
    // Symmetric Gauss–Seidel iterations from zero: still a fixed symmetric operator.
    std::fill(c.x.begin(), c.x.end(), 0.0);
    for (int s = 0; s < coarsest_sweeps; ++s) {
      detail::gauss_seidel_sweep(*c.a, c.b, c.inv_diag, c.x, true);
      c.halo.exchange(c.x);
      detail::gauss_seidel_sweep(*c.a, c.b, c.inv_diag, c.x, false);
      c.halo.exchange(c.x);
    }
    return;
  }
  const auto nu = static_cast<std::size_t>(coarsest_.n);
  auto &y = coarsest_.rhs;
  if (p.is_distributed()) {
    mpi_check(MPI_Allgatherv(c.b.data(), static_cast<int>(p.n_rows()), MPI_DOUBLE, y.data(),
                             coarsest_.counts.data(), coarsest_.displs.data(), MPI_DOUBLE,
                             p.layout().comm),
              "MPI_Allgatherv");
  } else {
    std::copy(c.b.begin(), c.b.end(), y.begin());
  }
  const auto &m = coarsest_.ldl;
  for (std::size_t i = 0; i < nu; ++i) {
    double s = y[i];
    for (std::size_t k = 0; k < i; ++k)
      s -= m[i * nu + k] * y[k];
    y[i] = s;
  }
  for (std::size_t i = 0; i < nu; ++i)
    y[i] *= m[i * nu + i];
  for (std::size_t i = nu; i-- > 0;) {
    const double yi = y[i];
    for (std::size_t k = 0; k < i; ++k)
      y[k] -= m[i * nu + k] * yi;
  }
  const auto r0 = static_cast<std::size_t>(p.layout().row_start);
  for (std::size_t i = 0; i < static_cast<std::size_t>(p.n_rows()); ++i)
    c.x[i] = y[r0 + i];
}

void AmgHierarchy::cycle(std::size_t l, bool residual) {
  Level &f = levels_[l];
  if (l + 1 == levels_.size()) {
    solve_coarsest(f);
    return;
  }
  const auto n = static_cast<std::size_t>(f.pattern->n_rows());
  std::fill(f.x.begin(), f.x.end(), 0.0);
  if (f.halo.empty()) {
    forward_sweep_residual<false>(*f.a, f.b, f.inv_diag, f.x, f.r);
  } else {
    forward_sweep_residual<true>(*f.a, f.b, f.inv_diag, f.x, f.r);
    f.halo.exchange(f.x);
    add_halo_residual(*f.a, f.halo_rows, f.x, f.r);
  }
  // Residual restricted by summing over each aggregate (P^T r).
  Level &c = levels_[l + 1];
  for (std::size_t ci = 0; ci < c.b.size(); ++ci) {
    double s = 0.0;
    for (auto m = f.member_ptr[ci]; m < f.member_ptr[ci + 1]; ++m)
      s += f.r[static_cast<std::size_t>(f.members[static_cast<std::size_t>(m)])];
    c.b[ci] = s;
  }
  // W-cycle below level 0 on 2-D-like and from level 0 on 3-D-like matrices, whose aggregates
  // of ~10 make the second coarse visit cheap: measured best of V / W-from-1 / W-from-0 (pitzDaily
  // 3-D 97 800 cells: 11.4 / 9.1 / 6.4 CG iterations, 0.050 / 0.043 / 0.037 s per p solve;
  // cavity 200²: 7.5 / 6.0 / 5.3 iterations, 0.0118 / 0.0109 / 0.0123 s). The second visit
  // applies the same symmetric operator again, so the cycle stays symmetric.
  const std::size_t w_from = passes_ >= 3 ? 0 : 1;
  const bool w = l >= w_from && l + 2 < levels_.size();
  cycle(l + 1, w);
  if (w) {
    // W-cycle: a second coarse cycle on the remaining coarse residual (left in c.r by the
    // first cycle's last sweep), e += M_c (b_c − A_c e).
    std::swap(c.x, c.e);
    std::swap(c.b, c.r);
    cycle(l + 1, false);
    const std::size_t nc = c.b.size();
    for (std::size_t i = 0; i < nc; ++i)
      c.x[i] += c.e[i];
  }
  for (std::size_t i = 0; i < n; ++i)
    f.x[i] += correction_scale * c.x[static_cast<std::size_t>(f.agg[i])];
  f.halo.exchange(f.x);
  if (!residual) {
    detail::gauss_seidel_sweep(*f.a, f.b, f.inv_diag, f.x, false);
  } else if (f.halo.empty()) {
    backward_sweep_residual<false>(*f.a, f.b, f.inv_diag, f.x, f.r);
  } else {
    // Halo changes of the sweep: old values kept, new ones exchanged, their difference used.
    const auto nh = f.x.size() - n;
    f.halo_old.assign(f.x.begin() + static_cast<std::ptrdiff_t>(n), f.x.end());
    backward_sweep_residual<true>(*f.a, f.b, f.inv_diag, f.x, f.r);
    f.halo.exchange(f.x);
    for (std::size_t h = 0; h < nh; ++h)
      f.halo_old[h] = f.x[n + h] - f.halo_old[h];
    // add_halo_residual reads the halo entries of a full-length vector: the changes in e's
    // place would need a copy; rows with halo columns are few, so apply them directly.
    const auto &p = f.a->pattern();
    const auto rp = p.row_ptr();
    const auto cols = p.local_cols();
    const auto vals = f.a->values();
    for (const Index i : f.halo_rows) {
      double s = 0.0;
      for (auto k = rp[static_cast<std::size_t>(i)]; k < rp[static_cast<std::size_t>(i) + 1]; ++k) {
        const auto col = static_cast<std::size_t>(cols[static_cast<std::size_t>(k)]);
        if (col >= n)
          s -= vals[static_cast<std::size_t>(k)] * f.halo_old[col - n];
      }
      f.r[static_cast<std::size_t>(i)] += s;
    }
  }
}

std::span<const double> AmgHierarchy::apply(std::span<const double> r) {
  if (levels_.empty())
    throw RunError("AmgHierarchy::apply before build");
  Level &f = levels_.front();
  const auto n = f.b.size();
  std::copy(r.begin(), r.begin() + static_cast<std::ptrdiff_t>(n), f.b.begin());
  cycle(0);
  return {f.x.data(), n};
}

void AmgHierarchy::apply(std::span<const double> r, std::span<double> z) {
  const auto x = apply(r);
  std::copy(x.begin(), x.end(), z.begin());
}

} // namespace vtank::linalg
