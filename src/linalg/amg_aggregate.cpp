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
};

Graph graph_of(const CsrMatrix &a) {
  const auto &p = a.pattern();
  const auto rp = p.row_ptr();
  const auto cols = p.local_cols();
  const auto vals = a.values();
  Graph g;
  g.n = p.n_rows();
  g.ptr.assign(static_cast<std::size_t>(g.n) + 1, 0);
  g.col.reserve(static_cast<std::size_t>(p.nnz()));
  g.w.reserve(static_cast<std::size_t>(p.nnz()));
  for (Index i = 0; i < g.n; ++i) {
    const auto iu = static_cast<std::size_t>(i);
    for (auto k = rp[iu]; k < rp[iu + 1]; ++k) {
      const auto ku = static_cast<std::size_t>(k);
      const Index j = cols[ku];
      if (j != i && j < g.n) {
        g.col.push_back(j);
        g.w.push_back(vals[ku]);
      }
    }
    g.ptr[iu + 1] = static_cast<Position>(g.col.size());
  }
  return g;
}

/// One matching pass (Notay 2010, Alg. 4.1, with OpenFOAM-pairGAMG-like joining): each
/// unmatched row in natural order pairs with its strongest unmatched neighbour if that coupling
/// is strong (−w_ij >= 0.25 max_k −w_ik); otherwise it joins the group of its strongest
/// neighbour if that group has fewer than 3 rows; otherwise it stays alone.
std::vector<Index> match(const Graph &g, Index &n_groups) {
  constexpr double theta = 0.25;
  std::vector<Index> id(static_cast<std::size_t>(g.n), -1);
  std::vector<unsigned char> size;
  size.reserve(static_cast<std::size_t>(g.n) / 2 + 1);
  for (Index i = 0; i < g.n; ++i) {
    const auto iu = static_cast<std::size_t>(i);
    if (id[iu] >= 0)
      continue;
    double strongest = 0.0, free_w = 0.0;
    Index strongest_j = -1, free_j = -1;
    for (auto k = g.ptr[iu]; k < g.ptr[iu + 1]; ++k) {
      const auto ku = static_cast<std::size_t>(k);
      const double w = -g.w[ku];
      const Index j = g.col[ku];
      if (w > strongest) {
        strongest = w;
        strongest_j = j;
      }
      if (w > free_w && id[static_cast<std::size_t>(j)] < 0) {
        free_w = w;
        free_j = j;
      }
    }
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

/// The graph of the pairs: couplings summed, couplings inside a pair dropped.
Graph coarsen(const Graph &g, const std::vector<Index> &id, Index n_coarse) {
  std::vector<Position> mptr(static_cast<std::size_t>(n_coarse) + 1, 0);
  for (Index i = 0; i < g.n; ++i)
    ++mptr[static_cast<std::size_t>(id[static_cast<std::size_t>(i)]) + 1];
  for (std::size_t c = 0; c < static_cast<std::size_t>(n_coarse); ++c)
    mptr[c + 1] += mptr[c];
  std::vector<Index> members(static_cast<std::size_t>(g.n));
  std::vector<Position> fill(mptr.begin(), mptr.end() - 1);
  for (Index i = 0; i < g.n; ++i)
    members[static_cast<std::size_t>(
        fill[static_cast<std::size_t>(id[static_cast<std::size_t>(i)])]++)] = i;
  Graph c;
  c.n = n_coarse;
  c.ptr.assign(static_cast<std::size_t>(n_coarse) + 1, 0);
  std::vector<Position> slot(static_cast<std::size_t>(n_coarse), -1);
  for (Index ci = 0; ci < n_coarse; ++ci) {
    const auto cu = static_cast<std::size_t>(ci);
    const auto row0 = static_cast<Position>(c.col.size());
    for (auto m = mptr[cu]; m < mptr[cu + 1]; ++m) {
      const auto iu = static_cast<std::size_t>(members[static_cast<std::size_t>(m)]);
      for (auto k = g.ptr[iu]; k < g.ptr[iu + 1]; ++k) {
        const auto ku = static_cast<std::size_t>(k);
        const Index cj = id[static_cast<std::size_t>(g.col[ku])];
        if (cj == ci)
          continue;
        auto &s = slot[static_cast<std::size_t>(cj)];
        if (s < row0) {
          s = static_cast<Position>(c.col.size());
          c.col.push_back(cj);
          c.w.push_back(0.0);
        }
        c.w[static_cast<std::size_t>(s)] += g.w[ku];
      }
    }
    c.ptr[cu + 1] = static_cast<Position>(c.col.size());
  }
  return c;
}

} // namespace

std::vector<Index> pairwise_aggregates(const CsrMatrix &a, int n_passes, Index &n_aggregates) {
  Graph g = graph_of(a);
  std::vector<Index> agg(static_cast<std::size_t>(g.n));
  for (Index i = 0; i < g.n; ++i)
    agg[static_cast<std::size_t>(i)] = i;
  n_aggregates = g.n;
  for (int pass = 0; pass < n_passes; ++pass) {
    Index n_pairs = 0;
    const auto id = match(g, n_pairs);
    for (auto &c : agg)
      c = id[static_cast<std::size_t>(c)];
    n_aggregates = n_pairs;
    if (pass + 1 < n_passes)
      g = coarsen(g, id, n_pairs);
  }
  return agg;
}

} // namespace vtank::linalg
