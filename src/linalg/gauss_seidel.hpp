#pragma once
/// Gauss–Seidel sweep and rank sum shared by SmoothSolver and the AMG smoother (internal).
#include "vtank/core/error.hpp"
#include "vtank/linalg/csr_matrix.hpp"

#include <mpi.h>

#include <cstddef>
#include <span>
#include <string>

namespace vtank::linalg::detail {

/// One Gauss–Seidel sweep over the owned rows (x holds owned then halo values):
/// x_i += (b_i − Σ_k a_ik x_k) / a_ii, the current x_i included in the sum so that the inner loop
/// needs no test for the diagonal. inv: 1 / a_ii.
inline void gauss_seidel_sweep(const CsrMatrix &a, std::span<const double> b,
                               std::span<const double> inv, std::span<double> x, bool forward) {
  const auto &p = a.pattern();
  const Position *rp = p.row_ptr().data();
  const Index *cols = p.local_cols().data();
  const double *vals = a.values().data();
  double *xd = x.data();
  const auto n = static_cast<std::ptrdiff_t>(p.n_rows());
  auto row = [&](std::ptrdiff_t i) {
    double s = b[static_cast<std::size_t>(i)];
    for (auto k = rp[i]; k < rp[i + 1]; ++k)
      s -= vals[k] * xd[cols[k]];
    xd[i] += s * inv[static_cast<std::size_t>(i)];
  };
  if (forward) {
    for (std::ptrdiff_t i = 0; i < n; ++i)
      row(i);
  } else {
    for (std::ptrdiff_t i = n - 1; i >= 0; --i)
      row(i);
  }
}

/// v[0..n) summed over the ranks of a distributed pattern (no-op in serial); `who` names the
/// caller in the RunError.
inline void sum_over_ranks(const CsrPattern &p, double *v, int n, const char *who) {
  if (!p.is_distributed())
    return;
  if (MPI_Allreduce(MPI_IN_PLACE, v, n, MPI_DOUBLE, MPI_SUM, p.layout().comm) != MPI_SUCCESS)
    throw RunError(std::string(who) + ": MPI_Allreduce failed");
}

} // namespace vtank::linalg::detail
