// AmgHierarchy set-up: levels, Galerkin coarse matrices, smoother diagonals (amg.hpp).
#include "vtank/core/error.hpp"
#include "vtank/linalg/amg.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

namespace vtank::linalg {
namespace {

/// Stop coarsening at this many global rows: the coarsest LDL^T (n³/6 operations) is
/// refactorised at every refresh; 400 rows cost ~5 ms per PISO corrector on 200², 150 rows 0.3.
constexpr GlobalIndex coarsest_rows = 150;
constexpr double min_shrink = 1.5; ///< stop when a level shrinks less than this
constexpr int max_levels = 30;

void mpi_check(int rc, const char *what) {
  if (rc != MPI_SUCCESS)
    throw RunError(std::string("AmgHierarchy: ") + what + " failed");
}

GlobalIndex global_sum(const CsrPattern &p, GlobalIndex v) {
  if (!p.is_distributed())
    return v;
  mpi_check(MPI_Allreduce(MPI_IN_PLACE, &v, 1, MPI_INT64_T, MPI_SUM, p.layout().comm),
            "MPI_Allreduce");
  return v;
}

/// 3-D-like stencil (more than 4.5 off-diagonal entries per row on average): 3 pairing passes.
int passes_for(const CsrPattern &p) {
  const GlobalIndex off = global_sum(p, p.nnz() - p.n_rows());
  const GlobalIndex rows = std::max<GlobalIndex>(1, p.n_global_rows());
  return static_cast<double>(off) / static_cast<double>(rows) > 4.5 ? 3 : 2;
}

} // namespace

GlobalIndex AmgHierarchy::global_rows(int l) const {
  return levels_.at(static_cast<std::size_t>(l)).pattern->n_global_rows();
}

double AmgHierarchy::operator_complexity() const {
  if (levels_.empty())
    return 0.0;
  GlobalIndex total = 0;
  for (const auto &l : levels_)
    total += global_sum(*l.pattern, l.pattern->nnz());
  return static_cast<double>(total) /
         static_cast<double>(global_sum(*levels_[0].pattern, levels_[0].pattern->nnz()));
}

AmgHierarchy::Level AmgHierarchy::make_coarse(Level &fine, std::vector<Index> agg_owned,
                                              Index n_coarse) {
  const CsrPattern &fp = *fine.pattern;
  const Index n = fp.n_rows(), nh = fp.n_halo();
  const bool dist = fp.is_distributed();
  RowLayout layout;
  layout.comm = fp.layout().comm;
  GlobalIndex start = 0;
  if (dist) {
    GlobalIndex mine = n_coarse;
    mpi_check(MPI_Exscan(&mine, &start, 1, MPI_INT64_T, MPI_SUM, layout.comm), "MPI_Exscan");
    int rank = 0;
    MPI_Comm_rank(layout.comm, &rank);
    if (rank == 0)
      start = 0;
    layout.row_start = start;
    layout.n_global = global_sum(fp, n_coarse);
  }
  // Aggregates of the halo cells: their owners' global aggregate ids through the fine halo.
  fine.agg = std::move(agg_owned);
  fine.agg.resize(static_cast<std::size_t>(n + nh), -1);
  if (dist) {
    std::vector<double> ids(static_cast<std::size_t>(n + nh), -1.0);
    for (Index i = 0; i < n; ++i)
      ids[static_cast<std::size_t>(i)] =
          static_cast<double>(start + fine.agg[static_cast<std::size_t>(i)]);
    fine.halo.exchange(ids);
    std::map<GlobalIndex, Index> local;
    for (Index h = 0; h < nh; ++h) {
      const auto g = static_cast<GlobalIndex>(ids[static_cast<std::size_t>(n + h)]);
      const auto [it, added] =
          local.emplace(g, n_coarse + static_cast<Index>(layout.halo_global.size()));
      if (added)
        layout.halo_global.push_back(g);
      fine.agg[static_cast<std::size_t>(n + h)] = it->second;
    }
  }
  // Members of each aggregate (counting sort).
  fine.member_ptr.assign(static_cast<std::size_t>(n_coarse) + 1, 0);
  for (Index i = 0; i < n; ++i)
    ++fine.member_ptr[static_cast<std::size_t>(fine.agg[static_cast<std::size_t>(i)]) + 1];
  for (std::size_t c = 0; c < static_cast<std::size_t>(n_coarse); ++c)
    fine.member_ptr[c + 1] += fine.member_ptr[c];
  fine.members.resize(static_cast<std::size_t>(n));
  {
    std::vector<Index> fill(fine.member_ptr.begin(), fine.member_ptr.end() - 1);
    for (Index i = 0; i < n; ++i)
      fine.members[static_cast<std::size_t>(
          fill[static_cast<std::size_t>(fine.agg[static_cast<std::size_t>(i)])]++)] = i;
  }
  // Coarse couplings: once per pair of owned aggregates, once per owned-halo pair.
  const Index n_local_c = n_coarse + static_cast<Index>(layout.halo_global.size());
  std::vector<Index> seen(static_cast<std::size_t>(n_local_c), -1);
  std::vector<Index> fo, fn;
  const auto rp = fp.row_ptr();
  const auto cols = fp.local_cols();
  for (Index c = 0; c < n_coarse; ++c) {
    const auto cu = static_cast<std::size_t>(c);
    for (auto m = fine.member_ptr[cu]; m < fine.member_ptr[cu + 1]; ++m) {
      const auto iu = static_cast<std::size_t>(fine.members[static_cast<std::size_t>(m)]);
      for (auto k = rp[iu]; k < rp[iu + 1]; ++k) {
        const Index cj = fine.agg[static_cast<std::size_t>(cols[static_cast<std::size_t>(k)])];
        if (cj <= c && cj < n_coarse)
          continue;
        auto &s = seen[static_cast<std::size_t>(cj)];
        if (s == c)
          continue;
        s = c;
        fo.push_back(c);
        fn.push_back(cj);
      }
    }
  }
  Level coarse;
  coarse.pattern = std::make_shared<CsrPattern>(n_coarse, fo, fn, std::move(layout));
  coarse.own = std::make_unique<CsrMatrix>(coarse.pattern);
  coarse.a = coarse.own.get();
  coarse.halo = CsrHalo(*coarse.pattern);
  return coarse;
}

void AmgHierarchy::galerkin(const Level &fine, CsrMatrix &coarse) {
  const CsrPattern &fp = *fine.pattern;
  const CsrPattern &cp = coarse.pattern();
  const auto rp = fp.row_ptr();
  const auto cols = fp.local_cols();
  const auto vals = fine.a->values();
  const auto crp = cp.row_ptr();
  const auto ccols = cp.local_cols();
  auto cvals = coarse.values();
  std::vector<double> acc(static_cast<std::size_t>(cp.n_rows() + cp.n_halo()), 0.0);
  for (Index c = 0; c < cp.n_rows(); ++c) {
    const auto cu = static_cast<std::size_t>(c);
    for (auto m = fine.member_ptr[cu]; m < fine.member_ptr[cu + 1]; ++m) {
      const auto iu = static_cast<std::size_t>(fine.members[static_cast<std::size_t>(m)]);
      for (auto k = rp[iu]; k < rp[iu + 1]; ++k) {
        const auto ku = static_cast<std::size_t>(k);
        acc[static_cast<std::size_t>(fine.agg[static_cast<std::size_t>(cols[ku])])] += vals[ku];
      }
    }
    for (auto k = crp[cu]; k < crp[cu + 1]; ++k) {
      const auto ku = static_cast<std::size_t>(k);
      auto &s = acc[static_cast<std::size_t>(ccols[ku])];
      cvals[ku] = s;
      s = 0.0;
    }
  }
}

void AmgHierarchy::set_smoother(Level &level, bool coarse) {
  const auto n = static_cast<std::size_t>(level.pattern->n_rows());
  level.inv_diag.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double d = level.a->diag(static_cast<Index>(i));
    // A zero diagonal on a coarse level is an aggregate without any coupling (a whole
    // isolated component of a singular matrix): its row is skipped by the smoother.
    level.inv_diag[i] = d > 0.0 ? 1.0 / d : 0.0;
  }
  if (level.b.size() != n) {
    const auto &p = *level.pattern;
    level.halo_rows.clear();
    for (Index i = 0; i < p.n_rows(); ++i)
      for (auto k = p.row_ptr()[static_cast<std::size_t>(i)];
           k < p.row_ptr()[static_cast<std::size_t>(i) + 1]; ++k)
        if (p.local_cols()[static_cast<std::size_t>(k)] >= p.n_rows()) {
          level.halo_rows.push_back(i);
          break;
        }
    level.x.assign(n + static_cast<std::size_t>(level.pattern->n_halo()), 0.0);
    for (auto *v : {&level.b, &level.r})
      v->assign(n, 0.0);
    if (coarse) // the W-cycle's first correction, swapped with x (the fine level needs none)
      level.e.assign(level.x.size(), 0.0);
  }
}

void AmgHierarchy::build(const CsrMatrix &a) {
  levels_.clear();
  const CsrPattern &p = a.pattern();
  int bad = 0;
  for (Index i = 0; i < p.n_rows(); ++i)
    bad += a.diag(i) > 0.0 && std::isfinite(a.diag(i)) ? 0 : 1;
  if (global_sum(p, bad) > 0)
    throw RunError("amg: the matrix has a zero, negative or non-finite diagonal entry (the "
                   "aggregation AMG needs a positive definite M-matrix-like system)");
  passes_ = passes_for(p);
  Level fine;
  fine.pattern = a.shared_pattern();
  fine.a = &a;
  fine.halo = CsrHalo(p);
  set_smoother(fine, false);
  levels_.push_back(std::move(fine));
  while (static_cast<int>(levels_.size()) < max_levels) {
    Level &f = levels_.back();
    const GlobalIndex n_f = f.pattern->n_global_rows();
    if (n_f <= coarsest_rows)
      break;
    Index n_c = 0;
    auto agg = pairwise_aggregates(*f.a, passes_, n_c);
    if (static_cast<double>(n_f) < min_shrink * static_cast<double>(global_sum(*f.pattern, n_c)))
      break;
    Level c = make_coarse(f, std::move(agg), n_c);
    galerkin(levels_.back(), *c.own);
    set_smoother(c, true);
    levels_.push_back(std::move(c));
  }
  factor_coarsest();
}

void AmgHierarchy::refresh(const CsrMatrix &a) {
  if (levels_.empty() || levels_.front().pattern != a.shared_pattern()) {
    build(a);
    return;
  }
  levels_.front().a = &a;
  set_smoother(levels_.front(), false);
  for (std::size_t l = 1; l < levels_.size(); ++l) {
    galerkin(levels_[l - 1], *levels_[l].own);
    set_smoother(levels_[l], true);
  }
  factor_coarsest();
}

} // namespace vtank::linalg
