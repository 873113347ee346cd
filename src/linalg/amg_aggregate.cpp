// Pairwise aggregation for AmgHierarchy (Notay 2010, ETNA 37, §3: matching by strongest negative
// coupling, passes composed through the summed coarse graph).
#include "vtank/linalg/amg.hpp"

#include <algorithm>
#include <cstddef>

namespace vtank::linalg {
namespace {

/// Rank-local graph: off-diagonal couplings between owned rows (the value sums of the
/// aggregated matrix; couplings to halo cells are left out, aggregates never cross ranks).
struct Graph {
  Index n = 0;
  std::vector<Position> ptr;
  std::vector<Index> col;
  std::vector<double> w;
  /// f(j, w_ij) for each coupling of row i.
  template <class F> void row(Index i, F &&f) const {
    const auto iu = static_cast<std::size_t>(i);
    for (auto k = ptr[iu]; k < ptr[iu + 1]; ++k)
      f(col[static_cast<std::size_t>(k)], w[static_cast<std::size_t>(k)]);
  }
};

/// The first pass reads the matrix itself (diagonal and halo columns skipped on the fly), so
/// the fine level is never copied into a Graph (its copy was the peak of the whole set-up).
struct MatrixRows {
  Index n = 0;
  const Position *rp = nullptr;
  const Index *cols = nullptr;
  const double *vals = nullptr;
  explicit MatrixRows(const CsrMatrix &a)
      : n(a.n_rows()), rp(a.pattern().row_ptr().data()), cols(a.pattern().local_cols().data()),
        vals(a.values().data()) {}
  template <class F> void row(Index i, F &&f) const {
    for (auto k = rp[i]; k < rp[i + 1]; ++k) {
      const Index j = cols[k];
      if (j != i && j < n)
        f(j, vals[k]);
    }
  }
};

/// One matching pass (Notay 2010, Alg. 4.1, with OpenFOAM-pairGAMG-like joining): each
/// unmatched row in natural order pairs with its strongest unmatched neighbour if that coupling
/// is strong (−w_ij >= 0.25 max_k −w_ik); otherwise it joins the group of its strongest
/// neighbour if that group has fewer than 3 rows; otherwise it stays alone.
template <class Rows> std::vector<Index> match(const Rows &g, Index n, Index &n_groups) {
  constexpr double theta = 0.25;
  std::vector<Index> id(static_cast<std::size_t>(n), -1);
  std::vector<unsigned char> size;
  size.reserve(static_cast<std::size_t>(n) / 2 + 1);
  for (Index i = 0; i < n; ++i) {
    const auto iu = static_cast<std::size_t>(i);
    if (id[iu] >= 0)
      continue;
    double strongest = 0.0, free_w = 0.0;
    Index strongest_j = -1, free_j = -1;
    g.row(i, [&](Index j, double wij) {
      const double w = -wij;
      if (w > strongest) {
        strongest = w;
        strongest_j = j;
      }
      if (w > free_w && id[static_cast<std::size_t>(j)] < 0) {
        free_w = w;
        free_j = j;
      }
    });
    if (free_j >= 0 && free_w >= theta * strongest) {
      id[iu] = id[static_cast<std::size_t>(free_j)] = static_cast<Index>(size.size());
      size.push_back(2);
    } else if (strongest_j >= 0 &&
               size[static_cast<std::size_t>(id[static_cast<std::size_t>(strongest_j)])] < 3) {
      const Index c = id[static_cast<std::size_t>(strongest_j)];
      id[iu] = c;
      ++size[static_cast<std::size_t>(c)];
    } else {
      id[iu] = static_cast<Index>(size.size());
      size.push_back(1);
    }
  }
  n_groups = static_cast<Index>(size.size());
  return id;
}

/// The graph of the pairs: couplings summed, couplings inside a pair dropped. The entries are
/// counted first, so the graph is allocated once at its exact size.
template <class Rows>
Graph coarsen(const Rows &g, Index n, const std::vector<Index> &id, Index n_coarse) {
  std::vector<Position> mptr(static_cast<std::size_t>(n_coarse) + 1, 0);
  for (Index i = 0; i < n; ++i)
    ++mptr[static_cast<std::size_t>(id[static_cast<std::size_t>(i)]) + 1];
  for (std::size_t c = 0; c < static_cast<std::size_t>(n_coarse); ++c)
    mptr[c + 1] += mptr[c];
  std::vector<Index> members(static_cast<std::size_t>(n));
  {
    std::vector<Position> fill(mptr.begin(), mptr.end() - 1);
    for (Index i = 0; i < n; ++i)
      members[static_cast<std::size_t>(
          fill[static_cast<std::size_t>(id[static_cast<std::size_t>(i)])]++)] = i;
  }
  Graph c;
  c.n = n_coarse;
  c.ptr.assign(static_cast<std::size_t>(n_coarse) + 1, 0);
  std::vector<Position> slot(static_cast<std::size_t>(n_coarse), -1);
  // Count: slot holds the last coarse row that saw each coarse column.
  for (Index ci = 0; ci < n_coarse; ++ci) {
    const auto cu = static_cast<std::size_t>(ci);
    Position count = 0;
    for (auto m = mptr[cu]; m < mptr[cu + 1]; ++m)
      g.row(members[static_cast<std::size_t>(m)], [&](Index j, double) {
        const Index cj = id[static_cast<std::size_t>(j)];
        auto &s = slot[static_cast<std::size_t>(cj)];
        if (cj != ci && s != ci) {
          s = ci;
          ++count;
        }
      });
    c.ptr[cu + 1] = c.ptr[cu] + count;
  }
  c.col.resize(static_cast<std::size_t>(c.ptr.back()));
  c.w.assign(c.col.size(), 0.0);
  std::fill(slot.begin(), slot.end(), -1);
  // Fill: slot holds the position of each coarse column in the current row (>= its start).
  for (Index ci = 0; ci < n_coarse; ++ci) {
    const auto cu = static_cast<std::size_t>(ci);
    const Position row0 = c.ptr[cu];
    Position next = row0;
    for (auto m = mptr[cu]; m < mptr[cu + 1]; ++m)
      g.row(members[static_cast<std::size_t>(m)], [&](Index j, double w) {
        const Index cj = id[static_cast<std::size_t>(j)];
        if (cj == ci)
          return;
        auto &s = slot[static_cast<std::size_t>(cj)];
        if (s < row0) {
          s = next++;
          c.col[static_cast<std::size_t>(s)] = cj;
        }
        c.w[static_cast<std::size_t>(s)] += w;
      });
  }
  return c;
}

} // namespace

std::vector<Index> pairwise_aggregates(const CsrMatrix &a, int n_passes, Index &n_aggregates) {
  const MatrixRows rows(a);
  std::vector<Index> agg = match(rows, rows.n, n_aggregates);
  if (n_passes < 2)
    return agg;
  Graph g = coarsen(rows, rows.n, agg, n_aggregates);
  for (int pass = 1; pass < n_passes; ++pass) {
    Index n_pairs = 0;
    const auto id = match(g, g.n, n_pairs);
    for (auto &c : agg)
      c = id[static_cast<std::size_t>(c)];
    n_aggregates = n_pairs;
    if (pass + 1 < n_passes)
      g = coarsen(g, g.n, id, n_pairs);
  }
  return agg;
}

} // namespace vtank::linalg
